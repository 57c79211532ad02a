#!/usr/bin/env bash
# Fetches the human reference walk from PyPI, the way a user gets any Python package: the source
# distribution of GaitAnalysisToolKit 0.2.0 (Cleveland State University's Human Motion and Control
# Lab; Apache-2.0 per its repository), pinned by its SHA-256 in tests/human-reference.txt, and
# extracts its 2D inverse dynamics test data (rawdata.txt: one person's sagittal markers and force
# plate, 3 s at 100 Hz; refresults.mat: the toolkit's own results on them; leg2d.m and its filter,
# the method) into target/human-reference/gaitanalysistoolkit-0.2.0/. Prints that folder.
# Idempotent: does nothing when the files are there. Uses .venv's pip when present, else python3's.
set -euo pipefail
cd "$(dirname "$0")/.."
dest=target/human-reference
out=$dest/gaitanalysistoolkit-0.2.0
files=(test/rawdata.txt test/refresults.mat leg2d.m myfiltfilt.m rtfilter.m)
if [[ -f $out/rawdata.txt && -f $out/refresults.mat ]]; then
  echo "$out"
  exit 0
fi
python=python3
[[ -x .venv/bin/python ]] && python=.venv/bin/python
mkdir -p "$dest/download"
# --no-binary: the sdist (the data are not in any wheel); --no-deps: the data only, not the package's
# dependencies; --require-hashes: the file whose results docs/human.md reports, bit for bit.
"$python" -m pip download --quiet --disable-pip-version-check --no-deps --no-binary :all: \
  --require-hashes -r tests/human-reference.txt -d "$dest/download" >&2
archive=$dest/download/GaitAnalysisToolKit-0.2.0.tar.gz
inner=GaitAnalysisToolKit-0.2.0/gaitanalysis/octave/2d_inverse_dynamics
tmp=$(mktemp -d "$dest/extract.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
tar -xzf "$archive" -C "$tmp" "${files[@]/#/$inner/}"
mkdir -p "$out.partial"
for f in "${files[@]}"; do
  cp "$tmp/$inner/$f" "$out.partial/$(basename "$f")"
done
rm -rf "$out"
mv "$out.partial" "$out"
echo "$out"

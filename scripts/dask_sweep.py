#!/usr/bin/env python3
"""Run an EcoWalker sweep's shards on a Dask cluster.

Each shard is one Dask task that runs `ecowalker sweep --spec SPEC --out-dir OUT --shard I/N` on a worker
(the workers must see the same `ecowalker` program, spec and output folder: a laptop, or a cluster's
shared file system). A failed task (a non-zero exit) is retried; because a shard computes only the
points the folder is missing, a retry redoes only what was lost.

    # a laptop: a LocalCluster with one worker per core
    python scripts/dask_sweep.py --spec sweep.json --out-dir sweep-out --shards 8

    # a running scheduler (e.g. `dask scheduler` plus `dask worker` processes)
    python scripts/dask_sweep.py --spec sweep.json --out-dir sweep-out --shards 8 --scheduler tcp://10.0.0.1:8786

    # a batch cluster through dask-jobqueue (pip install dask-jobqueue), in your own script:
    #   from dask_jobqueue import SLURMCluster
    #   cluster = SLURMCluster(cores=4, memory="4GB", walltime="01:00:00"); cluster.scale(jobs=8)
    #   run(Client(cluster), spec, out, shards=8, threads=4)

It prints one line per shard and ends with `ecowalker sweep status`; the exit code is non-zero
unless every point is done.
"""

import argparse
import json
import shutil
import subprocess
import sys
from pathlib import Path

from dask.distributed import Client, LocalCluster, as_completed


def run_shard(program, spec, out, index, count, threads):
    """One shard, on a worker. Raises (so that Dask retries) when the program fails."""
    cmd = [program, "sweep", "--spec", spec, "--out-dir", out, "--shard", f"{index}/{count}"]
    if threads:
        cmd += ["--threads", str(threads)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"shard {index}/{count} failed ({done.returncode}): {done.stderr.strip()[-2000:]}")
    return index, done.stderr.strip().splitlines()[-1] if done.stderr.strip() else ""


def run(client, spec, out, shards, threads=1, retries=2, program="ecowalker"):
    """Submits every shard and waits; returns the `sweep status` JSON."""
    futures = [
        client.submit(run_shard, program, spec, out, i, shards, threads, retries=retries, pure=False, key=f"shard-{i}-of-{shards}")
        for i in range(shards)
    ]
    failed = []
    for future in as_completed(futures):
        try:
            index, line = future.result()
            print(f"shard {index}/{shards}: {line}", flush=True)
        except Exception as e:  # a shard that failed after its retries
            failed.append(str(e))
            print(f"FAILED: {e}", file=sys.stderr, flush=True)
    status = subprocess.run(
        [program, "sweep", "status", "--spec", spec, "--out-dir", out, "--json", "-"], capture_output=True, text=True, check=True
    )
    report = json.loads(status.stdout)
    report["failed_shards"] = failed
    return report


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--spec", required=True)
    p.add_argument("--out-dir", dest="out", required=True)
    p.add_argument("--shards", type=int, required=True)
    p.add_argument("--scheduler", help="address of a running Dask scheduler (default: start a LocalCluster)")
    p.add_argument("--workers", type=int, default=None, help="LocalCluster workers (default: one per core)")
    p.add_argument("--wait-workers", type=int, default=0, help="with --scheduler: wait for this many workers first")
    p.add_argument("--threads", type=int, default=1, help="threads per shard")
    p.add_argument("--retries", type=int, default=2, help="retries of a failed shard")
    p.add_argument("--ecowalker", default=shutil.which("ecowalker") or "ecowalker", help="the ecowalker program")
    a = p.parse_args()
    if a.shards < 1:
        p.error("--shards must be at least 1")
    program = str(Path(a.ecowalker).resolve()) if Path(a.ecowalker).exists() else a.ecowalker
    spec, out = str(Path(a.spec).resolve()), str(Path(a.out).resolve())
    if a.scheduler:
        client = Client(a.scheduler)
        cluster = None
        if a.wait_workers:
            client.wait_for_workers(a.wait_workers, timeout=120)
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        report = run(client, spec, out, a.shards, a.threads, a.retries, program)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print(f"{report['done']}/{report['points']} points done, {report['missing']} missing", flush=True)
    sys.exit(0 if report["missing"] == 0 and not report["failed_shards"] else 1)


if __name__ == "__main__":
    main()

//! The FMUs on every platform they carry a binary for: Linux x86-64 natively, Windows x86-64 under
//! Wine, Linux aarch64 under qemu-user. Each is driven by the same small C importer
//! (tests/fmu/c-importer/closed_loop.c, over the FMI headers only) built for that platform, through
//! the closed loop of plant and controller, FMI 2.0 and 3.0, and compared with Linux x86-64.
//!
//! The foreign libraries come from scripts/build-fmu-platforms.sh (which scripts/test-all.sh runs
//! first; here it is run again and is a no-op when they are fresh), the Debian packages it and these
//! tests need are in its header and in scripts/test-all.sh.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use ecowalker_tests::{ecowalker, fixture_dir, foreign_platform_libs, python, repo, run_ok, run_stdout, venv_bin};

const WINE: &str = "/usr/lib/wine/wine64";
/// The closed loop's length: 10 s of walking (the robot is on its feet and stepping from about 1 s).
const DURATION_S: &str = "10";

/// The FMUs with every platform's binary, built once for all tests.
fn fmu_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = fixture_dir("platform-fmus");
        run_ok(ecowalker().args(["fmu", "build", "--out-dir"]).arg(&dir).args(foreign_platform_libs()));
        dir
    })
}

fn fmu(standard: &str, id: &str) -> PathBuf {
    fmu_dir().join(standard).join(format!("{id}.fmu"))
}

/// `fmpy info`, an importer's own reading of the archive, lists the x86-64 platforms (fmpy 0.3.32
/// names FMI 3.0's `x86_64-linux` / `x86_64-windows` as `linux64` / `win64` and has no name for an
/// ARM platform); the archive holds every platform's binary under the standard's folder names; and
/// the token of the one description is the Linux-only build's (the same on every platform).
#[test]
fn every_platform_is_in_the_archives_under_one_description() {
    let linux_only = fixture_dir("platform-linux-only");
    run_ok(ecowalker().args(["fmu", "build", "--out-dir"]).arg(&linux_only));
    let expected = [
        ("fmi2", "linux64, win64", vec!["binaries/linux64/{id}.so", "binaries/win64/{id}.dll"]),
        (
            "fmi3",
            "linux64, win64",
            vec!["binaries/x86_64-linux/{id}.so", "binaries/x86_64-windows/{id}.dll", "binaries/aarch64-linux/{id}.so"],
        ),
    ];
    for (standard, fmpy_platforms, binaries) in expected {
        for id in ["EcoWalkerPlant", "EcoWalkerController"] {
            let path = fmu(standard, id);
            let info = run_stdout(Command::new(venv_bin("fmpy")).arg("info").arg(&path));
            let line = info.lines().find(|l| l.trim_start().starts_with("Platforms")).expect("a Platforms line");
            assert_eq!(line.split_once("Platforms").unwrap().1.trim(), fmpy_platforms, "{standard}/{id}: {info}");
            let script = format!(
                "import zipfile, fmpy\n\
                 names = zipfile.ZipFile({path:?}).namelist()\n\
                 print(sorted(n for n in names if n.startswith('binaries/')))\n\
                 print([n for n in names if n.endswith('.xml')])\n\
                 print(fmpy.read_model_description({path:?}).guid)\n\
                 print(fmpy.read_model_description({other:?}).guid)",
                path = path.display().to_string(),
                other = linux_only.join(standard).join(format!("{id}.fmu")).display().to_string()
            );
            let out = ecowalker_tests::python_stdout(&script);
            let lines: Vec<&str> = out.lines().collect();
            let mut want: Vec<String> = binaries.iter().map(|b| format!("'{}'", b.replace("{id}", id))).collect();
            want.sort();
            assert_eq!(lines[0], format!("[{}]", want.join(", ")), "{standard}/{id}: the binaries");
            assert_eq!(lines[1], "['modelDescription.xml']", "{standard}/{id}: one description");
            assert_eq!(lines[2], lines[3], "{standard}/{id}: the token differs from the Linux-only build's");
        }
    }
}

/// `fmu build` refuses a library of the wrong platform with a message (bad input), not a silent FMU
/// that no importer of that platform can load.
#[test]
fn a_library_of_the_wrong_platform_is_refused() {
    let so = fmu_lib_here();
    let err = ecowalker_tests::run_err(
        ecowalker()
            .args(["fmu", "build", "--out-dir"])
            .arg(fixture_dir("platform-wrong"))
            .arg("--platform-lib")
            .arg(format!("x86_64-windows={}", so.display())),
    );
    assert!(err.contains("not a shared library for x86_64-windows") && err.contains("x86_64-linux"), "{err}");
    let err = ecowalker_tests::run_err(ecowalker().args(["fmu", "build", "--platform-lib", "macos=/bin/sh"]));
    assert!(err.contains("unknown platform macos"), "{err}");
}

fn fmu_lib_here() -> PathBuf {
    let exe = assert_cmd::cargo::cargo_bin("ecowalker");
    exe.parent().unwrap().join("libecowalker_fmu.so")
}

/// How a platform's importer is built and run.
struct Runner {
    platform: &'static str,
    fmi2_dir: Option<&'static str>,
    ext: &'static str,
    cc: &'static str,
    exe: &'static str,
    /// The program (and its leading arguments) that runs the importer: none, Wine or qemu.
    launcher: Vec<String>,
}

fn runners() -> Vec<Runner> {
    vec![
        Runner {
            platform: "x86_64-linux",
            fmi2_dir: Some("linux64"),
            ext: "so",
            cc: "gcc",
            exe: "closed_loop",
            launcher: vec![],
        },
        Runner {
            platform: "x86_64-windows",
            fmi2_dir: Some("win64"),
            ext: "dll",
            cc: "x86_64-w64-mingw32-gcc",
            exe: "closed_loop.exe",
            launcher: vec![WINE.into()],
        },
        Runner {
            platform: "aarch64-linux",
            fmi2_dir: None,
            ext: "so",
            cc: "aarch64-linux-gnu-gcc",
            exe: "closed_loop_arm",
            launcher: vec!["qemu-aarch64".into(), "-L".into(), "/usr/aarch64-linux-gnu".into()],
        },
    ]
}

/// The FMI headers: the standard's own, as the `fmi-sys` crate ships them (found through cargo).
fn fmi_headers() -> (PathBuf, PathBuf) {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let meta = run_stdout(
        Command::new(cargo)
            .args(["metadata", "--format-version", "1", "--locked", "--manifest-path"])
            .arg(repo().join("Cargo.toml")),
    );
    let meta: serde_json::Value = serde_json::from_str(&meta).unwrap();
    let manifest = meta["packages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "fmi-sys")
        .and_then(|p| p["manifest_path"].as_str())
        .expect("fmi-sys in the workspace's dependencies");
    let root = Path::new(manifest).parent().unwrap();
    (root.join("fmi-standard2/headers"), root.join("fmi-standard3/headers"))
}

/// Wine's prefix: kept between runs under target/tmp; made by scripts/wine-prefix.sh.
fn wine_prefix() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("wine-prefix")
}

/// Wine's own temporary directory (its server's socket), beside the prefix rather than in the
/// suite's temporary directory, which must be empty when the suite ends.
fn wine_tmp() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("wine-tmp")
}

/// Environment of every Wine program: the prefix, quiet, no Mono/Gecko installers, no display.
fn wine_env(cmd: &mut Command) -> &mut Command {
    cmd.env("WINEPREFIX", wine_prefix())
        .env("TMPDIR", wine_tmp())
        .env("WINEDEBUG", "-all")
        .env("WINEDLLOVERRIDES", "mscoree,mshtml=")
        .env_remove("DISPLAY")
}

/// Unpacks both FMUs of `standard` into `dir`, as an importer does (every platform's binary).
fn unpack(dir: &Path, standard: &str) {
    for id in ["EcoWalkerPlant", "EcoWalkerController"] {
        let into = dir.join(format!("{standard}-{id}"));
        run_ok(Command::new(python()).args(["-m", "zipfile", "-e"]).arg(fmu(standard, id)).arg(&into));
    }
}

/// Runs the importer of `r` for FMI `version` in `dir` (the FMUs unpacked there by `unpack`); returns the recording's text.
fn closed_loop(r: &Runner, version: &str, dir: &Path, wiring: &Path, stepping: &str) -> String {
    let standard = format!("fmi{version}");
    let platform_dir = if version == "2" { r.fmi2_dir.unwrap() } else { r.platform };
    let mut libs = Vec::new();
    for id in ["EcoWalkerPlant", "EcoWalkerController"] {
        // The archive's own binary for this platform, as `unpack` left it.
        let lib =
            Path::new(&format!("{standard}-{id}")).join("binaries").join(platform_dir).join(format!("{id}.{}", r.ext));
        assert!(dir.join(&lib).is_file(), "{standard}/{id} has no {}", lib.display());
        libs.push(lib);
    }
    let out = format!("{standard}-{stepping}-{}.csv", r.platform);
    let mut cmd = match r.launcher.split_first() {
        Some((program, args)) => {
            let mut c = Command::new(program);
            c.args(args).arg(r.exe);
            c
        }
        None => Command::new(dir.join(r.exe)),
    };
    // Relative paths: the same under Wine's Z: drive as here.
    cmd.current_dir(dir)
        .arg(version)
        .args(&libs)
        .arg(wiring.file_name().unwrap())
        .args([DURATION_S, "0.001", stepping, &out]);
    run_ok(wine_env(&mut cmd));
    std::fs::read_to_string(dir.join(&out)).unwrap()
}

/// The recording's rows as numbers (header checked equal).
fn rows(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let rec = ecowalker_io::recording_csv::read_from(text.as_bytes(), Path::new("the importer's output"))
        .unwrap_or_else(|e| panic!("{e}"));
    let rows = (0..rec.len()).map(|i| rec.columns.iter().map(|c| c[i]).collect()).collect();
    (rec.names, rows)
}

/// The closed loop of plant and controller over 10 s, FMI 2.0 and 3.0, stepping with a constant step
/// and with grid differences, gives on Windows (Wine) and on aarch64 (qemu) the Linux x86-64 results
/// bit for bit: every output of both FMUs, every millisecond; and Linux x86-64's equals `simulate`.
/// The physics and the CPG take their sines and cosines from the model's own fdlibm kernels (with
/// Windows' C runtime's, the knee's current differed in its 15th digit from 0.95 s on), and Rust
/// contracts no multiply-add into a fused one, so nothing differs by platform.
#[test]
fn closed_loop_gives_the_same_bits_on_every_platform() {
    let dir = fixture_dir("platform-loop");
    let (h2, h3) = fmi_headers();
    let source = repo().join("tests/fmu/c-importer/closed_loop.c");
    let runners = runners();
    for r in &runners {
        let mut cc = Command::new(r.cc);
        cc.arg("-O2").arg("-std=c99").arg("-Wall").arg("-Werror").arg("-I").arg(&h2).arg("-I").arg(&h3);
        cc.arg(&source).arg("-o").arg(dir.join(r.exe));
        if r.platform == "x86_64-linux" || r.platform == "aarch64-linux" {
            cc.arg("-ldl");
        }
        run_ok(&mut cc);
    }
    // The prefix is made before the suite by scripts/test-all.sh (this is then a no-op): made by the
    // first Windows program on a loaded machine, it can fail (see the script).
    run_ok(Command::new(repo().join("scripts/wine-prefix.sh")).arg(wine_prefix()).arg(wine_tmp()));
    for version in ["2", "3"] {
        let standard = format!("fmi{version}");
        unpack(&dir, &standard);
        let wiring = dir.join(format!("{standard}.wiring"));
        run_ok(
            Command::new(python())
                .arg(repo().join("tests/fmu/wiring.py"))
                .arg(fmu(&standard, "EcoWalkerPlant"))
                .arg(fmu(&standard, "EcoWalkerController"))
                .arg("1")
                .arg(&wiring),
        );
        for stepping in ["constant", "grid"] {
            let linux = closed_loop(&runners[0], version, &dir, &wiring, stepping);
            let (header, reference) = rows(&linux);
            assert!(
                header.len() > 30 && reference.len() == 10_000,
                "{} columns, {} rows",
                header.len(),
                reference.len()
            );
            // The walk is a walk (on the treadmill, so the trunk stays about where it started): the
            // trunk stays up and both hips swing.
            let col = |name: &str| header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no {name}"));
            let z = col("trunk_z_m");
            assert!(reference.iter().all(|r| r[z] > 0.2), "{standard} {stepping}: the robot fell");
            for hip in ["left_hip_angle_rad", "right_hip_angle_rad"] {
                let i = col(hip);
                let (lo, hi) =
                    reference[5000..].iter().fold((f64::MAX, f64::MIN), |(lo, hi), r| (lo.min(r[i]), hi.max(r[i])));
                assert!(hi - lo > 0.3, "{standard} {stepping}: {hip} swings {:.2} rad", hi - lo);
            }
            if stepping == "constant" {
                // And Linux x86-64's is `simulate`'s walk: every column the two recordings share.
                let sim = dir.join(format!("simulate-{standard}.csv"));
                run_ok(ecowalker().args(["simulate", "--duration", DURATION_S, "--transient", "1", "--out"]).arg(&sim));
                let (names, native) = rows(&std::fs::read_to_string(&sim).unwrap());
                let mut shared = 0;
                for (i, name) in header.iter().enumerate() {
                    let Some(j) = names.iter().position(|n| n == name) else { continue };
                    shared += 1;
                    for (k, (a, b)) in reference.iter().zip(&native).enumerate() {
                        assert!(
                            a[i].to_bits() == b[j].to_bits(),
                            "{standard}: {name} at row {k} differs from simulate"
                        );
                    }
                }
                assert!(shared > 30 && native.len() == reference.len(), "{shared} columns shared with simulate");
            }
            for r in runners.iter().skip(1) {
                if version == "2" && r.fmi2_dir.is_none() {
                    continue; // FMI 2.0 names no ARM platform
                }
                let text = closed_loop(r, version, &dir, &wiring, stepping);
                let (h, other) = rows(&text);
                assert_eq!(h, header, "{standard} {}: columns", r.platform);
                assert_eq!(other.len(), reference.len(), "{standard} {}: rows", r.platform);
                for (k, (a, b)) in other.iter().zip(&reference).enumerate() {
                    for (i, (x, y)) in a.iter().zip(b).enumerate() {
                        assert!(
                            x.to_bits() == y.to_bits(),
                            "{standard} {stepping} {}: {} at row {k} ({} s) is {x:e}, on Linux x86-64 {y:e}",
                            r.platform,
                            header[i],
                            b[0]
                        );
                    }
                }
            }
        }
    }
    // Wine's server outlives its programs by a few seconds: wait for it, so that no process of the
    // test is left running.
    run_ok(wine_env(&mut Command::new("wineserver")).arg("--wait"));
}

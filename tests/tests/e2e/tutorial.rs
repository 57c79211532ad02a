//! docs/tutorial.md runs as written: every `sh` block, in order, in one fresh folder that has the
//! repository's `examples/` beside it (the tutorial runs from the repository's root), with this
//! build's `ecowalker` and the project environment's `python3` and `rerun` on the PATH.

use std::process::Command;

use ecowalker_tests::{ecowalker, repo, venv_bin};

/// The `sh` blocks of a Markdown text, in order.
fn shell_blocks(markdown: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in markdown.lines() {
        match (&mut current, line.trim_start()) {
            (None, "```sh") => current = Some(String::new()),
            (Some(block), "```") => {
                blocks.push(std::mem::take(block));
                current = None;
            }
            (Some(block), _) => {
                block.push_str(line);
                block.push('\n');
            }
            _ => {}
        }
    }
    blocks
}

#[test]
fn every_block_of_the_tutorial_runs() {
    let text = std::fs::read_to_string(repo().join("docs/tutorial.md")).unwrap();
    let blocks = shell_blocks(&text);
    assert_eq!(blocks.len(), 4, "the tutorial's four walkthroughs");
    let dir = tempfile::tempdir().unwrap();
    std::os::unix::fs::symlink(repo().join("examples"), dir.path().join("examples")).unwrap();
    let bin = ecowalker().get_program().to_owned();
    let path = format!(
        "{}:{}:{}",
        std::path::Path::new(&bin).parent().unwrap().display(),
        venv_bin("python3").parent().unwrap().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    for (i, block) in blocks.iter().enumerate() {
        let out = Command::new("bash")
            .args(["-euo", "pipefail", "-c", block])
            .current_dir(dir.path())
            .env("PATH", &path)
            .output()
            .unwrap();
        let (stdout, stderr) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        assert!(out.status.success(), "block {} failed:\n{block}\n--- stdout\n{stdout}\n--- stderr\n{stderr}", i + 1);
        eprintln!("block {} ran:\n{stdout}", i + 1);
        match i {
            0 => assert!(stdout.contains("m/s)") && stdout.contains("OK"), "{stdout}"),
            1 => assert!(stdout.contains("walking speed"), "{stdout}"),
            2 => assert!(stdout.contains("done 9 / 9"), "{stdout}"),
            _ => assert!(stdout.contains("walking speed"), "{stdout}"),
        }
    }
    for file in ["dist/SHA256SUMS", "sol.rrd", "small-sweep.png", "bridge.csv", "truth.csv"] {
        assert!(dir.path().join(file).is_file(), "{file} was not written");
    }
}

//! The sources' shape: no import loop between the files of a crate, and functions a reader can
//! hold. `cargo test -p ecowalker-tests --test source_layout -- --nocapture` prints the graph's
//! loops and the longest functions.

use std::path::Path;

use ecowalker_tests::source_layout::{crates, functions};

/// Longer than this a function must say why in a comment right above it.
const MAX_FUNCTION_LINES: usize = 80;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

#[test]
fn no_crate_has_an_import_loop() {
    let mut found = Vec::new();
    for krate in crates(root()) {
        let n = krate.files.len();
        let loops = krate.loops();
        println!("{}: {n} files, {} loops", krate.name, loops.len());
        for l in loops {
            found.push(format!("{}: {}", krate.name, l.join(", ")));
        }
    }
    assert!(found.is_empty(), "import loops:\n{}", found.join("\n"));
}

#[test]
fn long_functions_say_why() {
    let mut all = Vec::new();
    for krate in crates(root()) {
        for source in krate.files.values() {
            let text = std::fs::read_to_string(&source.path).unwrap();
            all.extend(functions(&source.path, &text));
        }
    }
    all.sort_by_key(|f| std::cmp::Reverse(f.lines));
    for f in all.iter().take(10) {
        println!("{:4} lines  {}  {}:{}", f.lines, f.name, f.path.display(), f.line);
    }
    let unexplained: Vec<String> = all
        .iter()
        .filter(|f| f.lines > MAX_FUNCTION_LINES && !f.comment.contains("Long because"))
        .map(|f| format!("{} ({} lines) at {}:{}", f.name, f.lines, f.path.display(), f.line))
        .collect();
    assert!(
        unexplained.is_empty(),
        "functions over {MAX_FUNCTION_LINES} lines without a `// Long because` comment:\n{}",
        unexplained.join("\n")
    );
}

/// The reader itself: a loop it must find, and one it must not.
#[test]
fn the_import_reader_finds_a_loop_and_follows_reexports() {
    let dir = tempfile::tempdir().unwrap();
    let src = dir.path().join("k/src");
    std::fs::create_dir_all(&src).unwrap();
    std::fs::write(dir.path().join("k/Cargo.toml"), "").unwrap();
    std::fs::write(src.join("lib.rs"), "pub mod a;\npub mod b;\npub mod c;\npub use c::Thing;\n").unwrap();
    std::fs::write(src.join("a.rs"), "use crate::{b::f, Thing};\npub fn g() {}\n").unwrap();
    std::fs::write(src.join("b.rs"), "pub fn f() { crate::a::g() }\n").unwrap();
    std::fs::write(src.join("c.rs"), "pub struct Thing;\n#[cfg(test)]\nmod tests {\n    use crate::a::g;\n}\n")
        .unwrap();
    let krate = crates(dir.path()).pop().unwrap();
    let loops = krate.loops();
    assert_eq!(loops.len(), 1, "{loops:?}");
    assert_eq!(
        loops[0].len(),
        2,
        "a -> b and b -> a only (Thing is c's, re-exported by lib; tests left out): {loops:?}"
    );
    let text = "fn short() {}\n\nfn long() {\n    a();\n    b();\n}\n";
    let fs = functions(Path::new("x.rs"), text);
    assert_eq!(fs.iter().map(|f| (f.name.as_str(), f.lines)).collect::<Vec<_>>(), [("short", 1), ("long", 4)]);
}

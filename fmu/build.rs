//! Says what to install when libclang is missing: the `fmi-sys` crate generates the FMI bindings
//! with bindgen, which loads libclang at build time, and its own failure ("Unable to find
//! libclang") does not say which package brings it on the user's system.

use std::path::Path;

fn main() {
    println!("cargo:rerun-if-env-changed=LIBCLANG_PATH");
    if libclang_found() {
        return;
    }
    for line in [
        "libclang was not found, and the FMI bindings (fmi-sys, through bindgen) need it to build. Install it:",
        "  Debian/Ubuntu: sudo apt-get install libclang-dev",
        "  Fedora:        sudo dnf install clang-devel",
        "  Arch:          sudo pacman -S clang",
        "  macOS:         xcode-select --install   (or brew install llvm, then LIBCLANG_PATH=$(brew --prefix llvm)/lib)",
        "  elsewhere:     set LIBCLANG_PATH to the folder holding libclang",
    ] {
        println!("cargo:warning={line}");
    }
}

/// Where clang-sys looks first: LIBCLANG_PATH, the loader's cache, the usual library folders.
fn libclang_found() -> bool {
    if std::env::var_os("LIBCLANG_PATH").is_some() {
        return true;
    }
    if let Ok(out) = std::process::Command::new("ldconfig").arg("-p").output()
        && String::from_utf8_lossy(&out.stdout).contains("libclang")
    {
        return true;
    }
    let folders = [
        "/usr/lib",
        "/usr/lib64",
        "/usr/local/lib",
        "/usr/lib/x86_64-linux-gnu",
        "/usr/lib/aarch64-linux-gnu",
        "/Library/Developer/CommandLineTools/usr/lib",
        "/opt/homebrew/opt/llvm/lib",
        "/usr/local/opt/llvm/lib",
    ];
    let has_libclang = |dir: &Path| {
        std::fs::read_dir(dir)
            .is_ok_and(|entries| entries.flatten().any(|e| e.file_name().to_string_lossy().starts_with("libclang")))
    };
    folders.iter().map(Path::new).any(has_libclang)
        || ["/usr/lib", "/usr/lib64"].iter().any(|base| {
            std::fs::read_dir(base).is_ok_and(|entries| {
                entries
                    .flatten()
                    .filter(|e| e.file_name().to_string_lossy().starts_with("llvm"))
                    .any(|e| has_libclang(&e.path().join("lib")) || has_libclang(&e.path().join("lib64")))
            })
        })
}

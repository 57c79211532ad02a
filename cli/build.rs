//! Names the FMU library that the same build makes (ecowalker-fmu is a dependency of this program,
//! and cargo builds its `cdylib` beside its rlib in the `deps` folder), so that the program embeds
//! it and `ecowalker fmu build` works wherever the program is installed (`cargo install`).

use std::path::PathBuf;

fn main() {
    let out_dir = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    // OUT_DIR is <build dir>/<profile>/build/<package>-<hash>/out.
    let Some(profile_dir) = out_dir.ancestors().nth(3) else { return };
    let name = match std::env::var("CARGO_CFG_TARGET_OS").as_deref() {
        Ok("windows") => "ecowalker_fmu.dll",
        Ok("macos") => "libecowalker_fmu.dylib",
        _ => "libecowalker_fmu.so",
    };
    println!("cargo:rustc-env=ECOWALKER_FMU_CDYLIB={}", profile_dir.join("deps").join(name).display());
}

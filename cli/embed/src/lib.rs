//! `embedded_file!("VAR")`: `Some(bytes)` of the file that the environment variable `VAR` names at
//! compile time (set by the calling crate's build script), `None` when there is no such file.
//!
//! Why a macro: `include_bytes!` fails the compile when its file is missing, and the file here (the
//! FMU library, a `cdylib` built as a dependency of the program) exists only in a build that
//! generates code, not in `cargo check` or `cargo clippy`, which must still compile.

use proc_macro::TokenStream;

#[proc_macro]
pub fn embedded_file(input: TokenStream) -> TokenStream {
    let text = input.to_string();
    let var = text.trim().trim_matches('"');
    let code = match std::env::var(var) {
        Ok(path) if std::path::Path::new(&path).is_file() => {
            format!("::core::option::Option::Some::<&'static [u8]>(include_bytes!({path:?}))")
        }
        _ => "::core::option::Option::None::<&'static [u8]>".to_string(),
    };
    code.parse().unwrap_or_else(|_| "compile_error!(\"embedded_file: bad path\")".parse().unwrap())
}

//! Reads the workspace's Rust sources as text (they are `cargo fmt`-formatted, which makes the shape
//! of a line reliable) to measure two things a maintainer cares about: the import graph between the
//! files of one crate (to find loops) and the length of each function.
//!
//! The graph's edges are the paths a file names: `use` trees and inline `crate::`, `super::`,
//! `self::` and child-module paths. A path to an item that a module re-exports with `pub use` is
//! followed to the file that defines it, so `crate::Config` is an edge to config.rs, not to lib.rs.
//! Declaring a module (`mod x;`) is not an edge, and code under `#[cfg(test)]` is left out.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// One crate's source files, by module path (`["analysis", "cycles"]`; the root is `[]`).
pub struct Crate {
    pub name: String,
    pub files: BTreeMap<Vec<String>, Source>,
}

/// One file: its path and its text without tests and comments.
pub struct Source {
    pub path: PathBuf,
    pub code: String,
}

/// Every crate of the workspace under `root` (each folder with a Cargo.toml and a src/).
pub fn crates(root: &Path) -> Vec<Crate> {
    let mut dirs = Vec::new();
    collect_crate_dirs(root, &mut dirs);
    dirs.sort();
    dirs.into_iter()
        .map(|dir| {
            let mut files = BTreeMap::new();
            let src = dir.join("src");
            collect_files(&src, &src, &mut files);
            Crate { name: dir.strip_prefix(root).unwrap_or(&dir).display().to_string(), files }
        })
        .collect()
}

fn collect_crate_dirs(dir: &Path, out: &mut Vec<PathBuf>) {
    if dir.join("Cargo.toml").exists() && dir.join("src").is_dir() {
        out.push(dir.to_path_buf());
    }
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let path = entry.path();
        let name = entry.file_name().to_string_lossy().into_owned();
        if path.is_dir() && !name.starts_with('.') && name != "target" && name != "src" {
            collect_crate_dirs(&path, out);
        }
    }
}

fn collect_files(src: &Path, dir: &Path, out: &mut BTreeMap<Vec<String>, Source>) {
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let path = entry.path();
        if path.is_dir() {
            collect_files(src, &path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let rel = path.strip_prefix(src).unwrap().with_extension("");
            let mut module: Vec<String> = rel.iter().map(|s| s.to_string_lossy().into_owned()).collect();
            if matches!(module.last().map(String::as_str), Some("mod" | "lib" | "main")) {
                module.pop();
            }
            let text = std::fs::read_to_string(&path).unwrap();
            let code = inline_modules_as_the_file(&strip_comments(&without_tests(&text)));
            out.insert(module, Source { path, code });
        }
    }
}

/// The text with every `#[cfg(test)]` item removed (a module's braces, or one line).
pub fn without_tests(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < lines.len() {
        if lines[i].trim() == "#[cfg(test)]" {
            let indent = indent_of(lines[i]);
            let mut j = i + 1;
            if lines.get(j).is_some_and(|l| l.trim_end().ends_with('{')) {
                while j < lines.len() && !(indent_of(lines[j]) == indent && lines[j].trim() == "}") {
                    j += 1;
                }
            }
            i = j + 1;
            continue;
        }
        out.push_str(lines[i]);
        out.push('\n');
        i += 1;
    }
    out
}

/// The text with `super::` inside an inline `mod name { ... }` written `self::`: the graph's nodes
/// are files, and an inline module's parent is its own file.
fn inline_modules_as_the_file(text: &str) -> String {
    let mut out = String::new();
    let mut inside: Option<usize> = None;
    for line in text.lines() {
        let t = line.trim_start();
        match inside {
            Some(indent) if indent_of(line) == indent && t == "}" => inside = None,
            None if (t.starts_with("mod ") || t.starts_with("pub mod ")) && t.ends_with('{') => {
                inside = Some(indent_of(line))
            }
            _ => {}
        }
        out.push_str(&if inside.is_some() { line.replace("super::", "self::") } else { line.to_string() });
        out.push('\n');
    }
    out
}

fn indent_of(line: &str) -> usize {
    line.len() - line.trim_start().len()
}

/// The text with `//` comments removed (a `//` inside a string literal is kept).
fn strip_comments(text: &str) -> String {
    text.lines()
        .map(|line| {
            let mut in_str = false;
            let bytes = line.as_bytes();
            for i in 0..bytes.len() {
                match bytes[i] {
                    b'"' if i == 0 || bytes[i - 1] != b'\\' => in_str = !in_str,
                    b'/' if !in_str && bytes.get(i + 1) == Some(&b'/') => return &line[..i],
                    _ => {}
                }
            }
            line
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Paths (as segments) that a file's code names: every leaf of its `use` trees, and each inline path
/// that starts with `crate`, `super`, `self` or one of `children`.
fn named_paths(code: &str, children: &BTreeSet<String>) -> Vec<Vec<String>> {
    let mut paths = Vec::new();
    let mut rest = code;
    let mut outside_use = String::new();
    while let Some(pos) = find_use(rest) {
        outside_use.push_str(&rest[..pos]);
        let after = &rest[pos..];
        let start = after.find("use ").unwrap() + 4;
        let end = after[start..].find(';').map_or(after.len(), |e| start + e);
        use_tree_leaves(&after[start..end], &mut Vec::new(), &mut paths);
        rest = &after[(end + 1).min(after.len())..];
    }
    outside_use.push_str(rest);
    let chars: Vec<char> = outside_use.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        if is_ident(chars[i]) && (i == 0 || !(is_ident(chars[i - 1]) || chars[i - 1] == ':')) {
            let mut segs = Vec::new();
            let mut j = i;
            loop {
                let s = j;
                while j < chars.len() && is_ident(chars[j]) {
                    j += 1;
                }
                segs.push(chars[s..j].iter().collect::<String>());
                if chars.get(j) == Some(&':')
                    && chars.get(j + 1) == Some(&':')
                    && chars.get(j + 2).is_some_and(|c| is_ident(*c))
                {
                    j += 2;
                } else {
                    break;
                }
            }
            let first = segs[0].as_str();
            if segs.len() > 1 && (matches!(first, "crate" | "super" | "self") || children.contains(first)) {
                paths.push(segs);
            }
            i = j;
        } else {
            i += 1;
        }
    }
    paths
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Where the next `use` statement starts (at a line's start, after any visibility).
fn find_use(text: &str) -> Option<usize> {
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let t = line.trim_start();
        let t2 = t
            .strip_prefix("pub(crate) ")
            .or_else(|| t.strip_prefix("pub(super) "))
            .or_else(|| t.strip_prefix("pub "))
            .unwrap_or(t);
        if t2.starts_with("use ") {
            return Some(offset + (line.len() - t.len()));
        }
        offset += line.len();
    }
    None
}

fn use_tree_leaves(tree: &str, prefix: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    let tree = tree.trim();
    if let Some(open) = tree.find('{') {
        let head: Vec<String> =
            tree[..open].split("::").map(str::trim).filter(|s| !s.is_empty()).map(String::from).collect();
        let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
        let n = prefix.len();
        prefix.extend(head);
        let mut depth = 0;
        let mut start = 0;
        for (i, c) in inner.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    use_tree_leaves(&inner[start..i], prefix, out);
                    start = i + 1;
                }
                _ => {}
            }
        }
        use_tree_leaves(&inner[start..], prefix, out);
        prefix.truncate(n);
    } else if !tree.is_empty() {
        let path = tree.split(" as ").next().unwrap();
        let mut full = prefix.clone();
        full.extend(path.split("::").map(str::trim).map(String::from));
        out.push(full);
    }
}

impl Crate {
    /// The module `path` names from inside module `from`, as an absolute module path, or None
    /// for a path outside the crate (std, another crate).
    fn absolute(&self, from: &[String], path: &[String]) -> Option<Vec<String>> {
        let mut here = from.to_vec();
        let mut segs = path;
        match segs.first().map(String::as_str) {
            Some("crate") => {
                here.clear();
                segs = &segs[1..];
            }
            Some("self") => segs = &segs[1..],
            Some("super") => {
                while segs.first().map(String::as_str) == Some("super") {
                    here.pop();
                    segs = &segs[1..];
                }
            }
            Some(first) => {
                let mut child = from.to_vec();
                child.push(first.to_string());
                if !self.files.contains_key(&child) {
                    return None;
                }
            }
            None => return None,
        }
        here.extend(segs.iter().cloned());
        Some(here)
    }

    /// The file that defines what the absolute path names: its longest prefix that is a file,
    /// following that file's `pub use` re-exports of the item. A `#[macro_export]` macro lives at
    /// the crate's root by name but belongs to the file that defines it.
    fn defining_file(&self, path: &[String], depth: usize) -> Vec<String> {
        if path.len() == 1
            && let Some((module, _)) =
                self.files.iter().find(|(_, s)| s.code.contains(&format!("macro_rules! {} {{", path[0])))
        {
            return module.clone();
        }
        let mut n = path.len();
        while n > 0 && !self.files.contains_key(&path[..n]) {
            n -= 1;
        }
        let module = path[..n].to_vec();
        if depth < 8
            && let Some(item) = path.get(n)
            && let Some(target) = self.reexports(&module).get(item)
        {
            let mut full = target.clone();
            full.extend(path[n + 1..].iter().cloned());
            return self.defining_file(&full, depth + 1);
        }
        module
    }

    /// A module's `pub use` re-exports: item name -> absolute path.
    fn reexports(&self, module: &[String]) -> BTreeMap<String, Vec<String>> {
        let mut out = BTreeMap::new();
        let Some(source) = self.files.get(module) else { return out };
        for line in source.code.lines() {
            let t = line.trim_start();
            if let Some(tree) = t.strip_prefix("pub use ").or_else(|| t.strip_prefix("pub(crate) use ")) {
                let mut leaves = Vec::new();
                use_tree_leaves(tree.trim_end_matches(';'), &mut Vec::new(), &mut leaves);
                for leaf in leaves {
                    let name = tree.split(" as ").nth(1).map(|s| s.trim_end_matches(';').trim().to_string());
                    if let Some(abs) = self.absolute(module, &leaf) {
                        let key = name.filter(|_| !tree.contains('{')).unwrap_or_else(|| leaf.last().unwrap().clone());
                        out.insert(key, abs);
                    }
                }
            }
        }
        out
    }

    /// The import graph: each file -> the files it names.
    pub fn imports(&self) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
        let mut graph = BTreeMap::new();
        for (module, source) in &self.files {
            let children: BTreeSet<String> = self
                .files
                .keys()
                .filter(|k| k.len() == module.len() + 1 && k.starts_with(module))
                .map(|k| k.last().unwrap().clone())
                .collect();
            let mut targets = BTreeSet::new();
            for path in named_paths(&source.code, &children) {
                if let Some(abs) = self.absolute(module, &path) {
                    let file = self.defining_file(&abs, 0);
                    if &file != module {
                        targets.insert(file);
                    }
                }
            }
            graph.insert(module.clone(), targets);
        }
        graph
    }

    /// The import loops: each strongly connected set of two or more files, as its edges
    /// (`a.rs -> b.rs`).
    pub fn loops(&self) -> Vec<Vec<String>> {
        let graph = self.imports();
        let nodes: Vec<&Vec<String>> = graph.keys().collect();
        let reach = |from: &Vec<String>| {
            let mut seen = BTreeSet::new();
            let mut stack = vec![from.clone()];
            while let Some(n) = stack.pop() {
                for t in graph.get(&n).into_iter().flatten() {
                    if seen.insert(t.clone()) {
                        stack.push(t.clone());
                    }
                }
            }
            seen
        };
        let reaches: BTreeMap<&Vec<String>, BTreeSet<Vec<String>>> = nodes.iter().map(|n| (*n, reach(n))).collect();
        let mut done = BTreeSet::new();
        let mut loops = Vec::new();
        for n in &nodes {
            if done.contains(*n) || !reaches[n].contains(*n) {
                continue;
            }
            let set: Vec<&Vec<String>> =
                nodes.iter().copied().filter(|m| reaches[n].contains(*m) && reaches[*m].contains(*n)).collect();
            let name = |m: &Vec<String>| self.files[m].path.display().to_string();
            let mut edges = Vec::new();
            for m in &set {
                done.insert((*m).clone());
                for t in graph[*m].iter().filter(|t| set.contains(t)) {
                    edges.push(format!("{} -> {}", name(m), name(t)));
                }
            }
            loops.push(edges);
        }
        loops
    }
}

/// A function's name, file, first line and length in lines.
pub struct Function {
    pub name: String,
    pub path: PathBuf,
    pub line: usize,
    pub lines: usize,
    /// The comment lines right above it (its doc and any `//` note).
    pub comment: String,
}

/// Every function outside `#[cfg(test)]` code in the file's text, with its length from its
/// signature's first line to its closing brace.
pub fn functions(path: &Path, text: &str) -> Vec<Function> {
    let text = without_tests(text);
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let Some(name) = fn_name(line) else { continue };
        let indent = indent_of(line);
        let mut end = i;
        while end < lines.len() {
            let l = lines[end];
            if end == i && (l.trim_end().ends_with('}') || l.trim_end().ends_with(';')) && !l.trim_end().ends_with("{")
            {
                break;
            }
            if end > i && indent_of(l) == indent && (l.trim() == "}" || l.trim_start().starts_with("} ")) {
                break;
            }
            if end > i
                && indent_of(l) == indent
                && l.trim_end().ends_with(';')
                && !lines[i..end].iter().any(|l| l.trim_end().ends_with('{'))
            {
                break;
            }
            end += 1;
        }
        let mut k = i;
        let mut comment = Vec::new();
        while k > 0 && {
            let t = lines[k - 1].trim_start();
            t.starts_with("//") || t.starts_with("#[")
        } {
            k -= 1;
            comment.push(lines[k].trim());
        }
        comment.reverse();
        out.push(Function {
            name,
            path: path.to_path_buf(),
            line: i + 1,
            lines: end - i + 1,
            comment: comment.join("\n"),
        });
    }
    out
}

fn fn_name(line: &str) -> Option<String> {
    let mut t = line.trim_start();
    for prefix in
        ["pub(crate) ", "pub(super) ", "pub ", "const ", "async ", "unsafe ", "extern \"C\" ", "extern \"C-unwind\" "]
    {
        if let Some(rest) = t.strip_prefix(prefix) {
            t = rest;
        }
    }
    for prefix in ["const ", "async ", "unsafe ", "extern \"C\" ", "extern \"C-unwind\" "] {
        if let Some(rest) = t.strip_prefix(prefix) {
            t = rest;
        }
    }
    let rest = t.strip_prefix("fn ")?;
    let name: String = rest.chars().take_while(|c| is_ident(*c)).collect();
    (!name.is_empty()).then_some(name)
}

//! docs/cli.md's list of commands and options, from the program's own command-line definition, so
//! that the docs cannot drift from `--help`.

/// Every visible command (and subcommand) of `root` with what it does and its options.
pub fn list(root: &clap::Command) -> String {
    let mut summary = String::from("| command | what it does |\n|---|---|\n");
    let mut details = String::new();
    for (path, cmd) in visible(root, "ecowalker") {
        let about = cmd.get_about().map(|a| a.to_string()).unwrap_or_default();
        summary.push_str(&format!("| [`{path}`](#{}) | {} |\n", anchor(&path), about.replace('|', "\\|")));
        if cmd.has_subcommands() && cmd.get_arguments().all(|a| a.get_id() == "help") {
            continue;
        }
        details.push_str(&format!("\n### {path}\n\n{about}\n\n"));
        let options: Vec<_> = cmd.get_arguments().filter(|a| !a.is_hide_set() && a.get_id() != "help").collect();
        if !options.is_empty() {
            details.push_str("| option | meaning |\n|---|---|\n");
        }
        for arg in options {
            let values = arg
                .get_value_names()
                .map(|v| v.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(" "))
                .unwrap_or_else(|| arg.get_id().as_str().to_uppercase());
            let takes_value = arg.get_num_args().is_some_and(|n| n.takes_values());
            let name = match arg.get_long() {
                Some(long) if takes_value => format!("--{long} {values}"),
                Some(long) => format!("--{long}"),
                None => values,
            };
            let help = arg.get_help().map(|h| h.to_string()).unwrap_or_default().replace('|', "\\|").replace('\n', " ");
            let default: Vec<String> =
                arg.get_default_values().iter().map(|v| v.to_string_lossy().into_owned()).collect();
            let default = if default.is_empty() || !takes_value {
                String::new()
            } else {
                format!(" (default: {})", default.join(","))
            };
            details.push_str(&format!("| `{name}` | {help}{default} |\n"));
        }
    }
    format!("{summary}{details}")
}

/// The visible commands under `cmd`, depth first, with their full names.
fn visible<'a>(cmd: &'a clap::Command, prefix: &str) -> Vec<(String, &'a clap::Command)> {
    let mut out = Vec::new();
    for sub in cmd.get_subcommands().filter(|s| !s.is_hide_set() && s.get_name() != "help") {
        let path = format!("{prefix} {}", sub.get_name());
        out.push((path.clone(), sub));
        out.extend(visible(sub, &path));
    }
    out
}

/// GitHub's anchor of a heading `### ecowalker sweep map`.
fn anchor(heading: &str) -> String {
    heading.to_lowercase().replace(' ', "-")
}

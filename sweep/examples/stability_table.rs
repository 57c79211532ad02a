//! The README's stability table of the paper's three configurations, printed: what
//! `ecowalker figures --table stability` prints, as an example so that scripts/stability-before.sh
//! can build it against an earlier model (the command-line program there has no `stability`).

fn main() {
    match ecowalker_sweep::stability::paper_reports(None) {
        Ok(reports) => print!("{}", ecowalker_sweep::stability::markdown_table(&reports)),
        Err(e) => {
            eprintln!("stability_table: {e}");
            std::process::exit(1);
        }
    }
}

//! `ecowalker sweep`: run a sweep spec on all cores (or one shard of it), say what a folder holds,
//! write a Slurm job-array script, draw the map of two swept parameters.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use ecowalker_sweep::runner::{self, Progress, RunOptions};
use ecowalker_sweep::{Shard, Spec, Sweep, slurm, store};

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct Args {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(clap::Subcommand)]
enum Command {
    /// Say which points of a spec a folder holds and which are missing.
    #[command(after_help = "Examples:\n  \
        ecowalker sweep status --out-dir map-out --shards 4\n  \
        ecowalker sweep status --out-dir map-out --json -")]
    Status(StatusArgs),
    /// Write an `sbatch --array` script whose tasks each run one shard.
    #[command(after_help = "Example:\n  \
        ecowalker sweep slurm-script --spec sweeps/stiffness-map.json --shards 8 --out-dir map-out --out map.sbatch")]
    SlurmScript(SlurmArgs),
    /// Draw a metric over two swept parameters: a heatmap PNG, and optionally a Rerun recording.
    #[command(after_help = "Example:\n  \
        ecowalker sweep map --out-dir map-out --metrics speed_mps,cot_total --png map.png --rrd map.rrd")]
    Map(MapArgs),
}

#[derive(clap::Args)]
struct RunArgs {
    /// The sweep spec (JSON; see docs/sweeps.md).
    #[arg(long, required = true)]
    spec: Option<PathBuf>,
    /// Run only shard I of N (0 <= I < N): the points whose id % N == I.
    #[arg(long, value_name = "I/N", value_parser = Shard::parse)]
    shard: Option<Shard>,
    /// Folder of the results (one Parquet file per shard).
    #[arg(long, value_name = "DIR", default_value = "sweep-out")]
    out_dir: PathBuf,
    #[command(flatten)]
    threads: crate::threads::Threads,
    /// Save finished points after this many (or every 10 s): what an interruption can lose at most.
    #[arg(long, default_value_t = 64)]
    save_every: usize,
}

#[derive(clap::Args)]
struct StatusArgs {
    /// The sweep spec (default: the one the sweep saved in --out-dir).
    #[arg(long)]
    spec: Option<PathBuf>,
    /// Folder of the results.
    #[arg(long, value_name = "DIR", default_value = "sweep-out")]
    out_dir: PathBuf,
    /// Also say what is missing per shard of N.
    #[arg(long)]
    shards: Option<u64>,
    /// Also write the status as JSON to FILE (`-`: standard output, instead of the text).
    #[arg(long, value_name = "FILE.json")]
    json: Option<PathBuf>,
}

#[derive(clap::Args)]
struct SlurmArgs {
    #[arg(long)]
    spec: PathBuf,
    /// Array tasks (shards).
    #[arg(long)]
    shards: u64,
    /// Folder of the results, which the tasks write.
    #[arg(long, value_name = "DIR", default_value = "sweep-out")]
    out_dir: PathBuf,
    /// CPUs per task.
    #[arg(long, default_value_t = 2)]
    cpus_per_task: u32,
    /// Time limit per task (Slurm's format).
    #[arg(long, default_value = "01:00:00")]
    time: String,
    /// Partition (default: the cluster's default).
    #[arg(long)]
    partition: Option<String>,
    /// Folder of the tasks' logs.
    #[arg(long, value_name = "DIR", default_value = "sweep-logs")]
    logs_dir: PathBuf,
    /// Script to write (default: standard output).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(clap::Args)]
struct MapArgs {
    /// The sweep spec (default: the one the sweep saved in --out-dir).
    #[arg(long)]
    spec: Option<PathBuf>,
    /// Folder of the results.
    #[arg(long, value_name = "DIR", default_value = "sweep-out")]
    out_dir: PathBuf,
    /// Metrics to draw, one panel each.
    #[arg(long, value_delimiter = ',', default_value = "speed_mps,cot_total,ankle_power_amplification")]
    metrics: Vec<String>,
    /// The PNG to write.
    #[arg(long, default_value = "stiffness-map.png")]
    png: PathBuf,
    /// Also write the map as a Rerun recording.
    #[arg(long, value_name = "FILE.rrd")]
    rrd: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<()> {
    match args.command {
        Some(Command::Status(a)) => status(a),
        Some(Command::SlurmScript(a)) => slurm_script(a),
        Some(Command::Map(a)) => map(a),
        None => sweep(args.run),
    }
}

/// The program and version written into every file.
pub fn program() -> String {
    format!("ecowalker {}", env!("CARGO_PKG_VERSION"))
}

pub fn load(spec: &Path) -> Result<Sweep> {
    SpecText::read(spec)?.resolve(&format!("sweep spec {}", spec.display()))
}

/// The spec a sweep saves in its output folder, so that `status` and `map` need only the folder.
// Hidden (as `.progress`), so that readers of the folder as a Parquet dataset skip it.
const SAVED_SPEC: &str = ".sweep-spec.json";

/// A spec's text and the folder its relative paths are read from: what a sweep saves.
#[derive(serde::Serialize, serde::Deserialize)]
struct SpecText {
    spec: String,
    dir: PathBuf,
}

impl SpecText {
    fn read(path: &Path) -> Result<SpecText> {
        let (spec, dir) = Spec::read_text(path)?;
        // Absolute: the saved copy is read from another working directory too.
        let dir = std::path::absolute(if dir.as_os_str().is_empty() { Path::new(".") } else { &dir })?;
        Ok(SpecText { spec, dir })
    }

    fn resolve(&self, what: &str) -> Result<Sweep> {
        let s = Spec::parse(&self.spec).with_context(|| format!("in {what}"))?;
        s.resolve(&self.dir).with_context(|| format!("in {what}"))
    }
}

/// `--spec`, or the spec saved in `out` by the sweep that wrote it.
fn load_or_saved(spec: Option<&Path>, out: &Path) -> Result<Sweep> {
    if let Some(spec) = spec {
        return load(spec);
    }
    let path = out.join(SAVED_SPEC);
    let text = std::fs::read_to_string(&path).map_err(|e| {
        crate::bad_input!("no --spec, and no spec saved in {} ({}: {e})", out.display(), path.display())
    })?;
    let saved: SpecText = serde_json::from_str(&text).with_context(|| format!("in {}", path.display()))?;
    saved.resolve(&format!("the spec saved in {}", path.display()))
}

fn sweep(a: RunArgs) -> Result<()> {
    let spec = a.spec.expect("clap requires --spec");
    // Read once: resolved here, saved beside the results below.
    let text = SpecText::read(&spec)?;
    let sweep = text.resolve(&format!("sweep spec {}", spec.display()))?;
    let shard = a.shard.unwrap_or(Shard::ALL);
    if a.save_every == 0 {
        return Err(crate::bad_input!("--save-every must be at least 1"));
    }
    let options = RunOptions { save_every_points: a.save_every, ..RunOptions::new(a.threads.count()?, &program()) };
    std::fs::create_dir_all(&a.out_dir).with_context(|| format!("creating {}", a.out_dir.display()))?;
    crate::output::write_json(&a.out_dir.join(SAVED_SPEC), &text)?;
    eprintln!(
        "sweep {}: {} points over {}, shard {}/{}, results in {}",
        sweep.name,
        sweep.len(),
        sweep.parameters.join(" x "),
        shard.index,
        shard.count,
        a.out_dir.display()
    );
    let mut progress = crate::report::BatchProgress::new("points");
    let report = runner::run_shard(&sweep, &a.out_dir, shard, &options, &mut |p: &Progress| {
        let status = || format!("points: computed {}, walked {}, fell {}", p.computed, p.walked, p.fell);
        progress.update(p.already_done + p.computed, p.total, status);
    })?;
    progress.finish();
    let p = &report.progress;
    eprintln!(
        "computed {} points in {:.1} s ({} already done): walked {}, fell {}, other {}",
        p.computed, report.wall_s, p.already_done, p.walked, p.fell, p.other
    );
    match &report.file {
        Some(f) => outln!("{}", f.display())?,
        None => outln!("nothing was missing in shard {}/{}", shard.index, shard.count)?,
    }
    Ok(())
}

#[derive(serde::Serialize)]
struct StatusJson {
    sweep: String,
    spec_hash: String,
    points: u64,
    done: u64,
    missing: u64,
    missing_ids: Vec<u64>,
    files: Vec<String>,
    shards: Vec<ShardStatus>,
}

#[derive(serde::Serialize)]
struct ShardStatus {
    shard: String,
    points: u64,
    done: u64,
    missing: u64,
}

fn status(a: StatusArgs) -> Result<()> {
    let sweep = load_or_saved(a.spec.as_deref(), &a.out_dir)?;
    let contents = store::scan(&a.out_dir, &sweep)?;
    let missing: Vec<u64> = (0..sweep.len()).filter(|id| !contents.done.contains(id)).collect();
    let shards = match a.shards {
        Some(0) => return Err(crate::bad_input!("--shards must be at least 1")),
        Some(n) => (0..n)
            .map(|index| {
                let s = Shard { index, count: n };
                let points = s.ids(sweep.len()).count() as u64;
                let miss = missing.iter().filter(|&&id| s.contains(id)).count() as u64;
                ShardStatus { shard: format!("{index}/{n}"), points, done: points - miss, missing: miss }
            })
            .collect(),
        None => Vec::new(),
    };
    let report = StatusJson {
        sweep: sweep.name.clone(),
        spec_hash: sweep.hash.clone(),
        points: sweep.len(),
        done: contents.done.len() as u64,
        missing: missing.len() as u64,
        missing_ids: missing.clone(),
        files: contents.files.iter().map(|f| f.path.display().to_string()).collect(),
        shards,
    };
    match a.json.as_deref() {
        Some(p) if p == Path::new("-") => {
            outln!("{}", serde_json::to_string_pretty(&report)?)?;
            return Ok(());
        }
        Some(p) => crate::output::write_json(p, &report)?,
        None => {}
    }
    outln!("sweep {} ({} points, spec {})", report.sweep, report.points, &report.spec_hash[..12])?;
    outln!("done {} / {}, missing {}", report.done, report.points, report.missing)?;
    if !missing.is_empty() {
        outln!("missing ids: {}", ranges(&missing))?;
    }
    for s in &report.shards {
        outln!("  shard {:>7}: {:>6} points, {:>6} done, {:>6} missing", s.shard, s.points, s.done, s.missing)?;
    }
    Ok(())
}

/// `0-3, 7, 9-12`.
fn ranges(ids: &[u64]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < ids.len() {
        let mut j = i;
        while j + 1 < ids.len() && ids[j + 1] == ids[j] + 1 {
            j += 1;
        }
        parts.push(if i == j { ids[i].to_string() } else { format!("{}-{}", ids[i], ids[j]) });
        i = j + 1;
    }
    parts.join(", ")
}

fn slurm_script(a: SlurmArgs) -> Result<()> {
    let _ = load(&a.spec)?; // a bad spec fails here, not in every array task
    if a.shards == 0 {
        return Err(crate::bad_input!("--shards must be at least 1"));
    }
    let exe = std::env::current_exe().context("cannot find this program's path")?;
    let abs = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    let script = slurm::script(&slurm::ScriptOptions {
        program: abs(&exe),
        spec: abs(&a.spec),
        out: abs(&a.out_dir),
        logs: abs(&a.logs_dir),
        shards: a.shards,
        cpus_per_task: a.cpus_per_task,
        time: a.time,
        partition: a.partition,
        job_name: "ecowalker-sweep".into(),
    })?;
    // Slurm does not create the folder of the tasks' logs.
    std::fs::create_dir_all(&a.logs_dir).with_context(|| format!("creating {}", a.logs_dir.display()))?;
    match &a.out {
        Some(path) => {
            ecowalker_io::atomic::write_bytes(path, script.as_bytes())?;
            eprintln!("wrote {} (submit it with: sbatch {})", path.display(), path.display());
        }
        None => out!("{script}")?,
    }
    Ok(())
}

fn map(a: MapArgs) -> Result<()> {
    let sweep = load_or_saved(a.spec.as_deref(), &a.out_dir)?;
    let table = store::read_all(&a.out_dir, &sweep)?;
    let maps = ecowalker_sweep::heatmap::maps(&sweep, &table, &a.metrics)?;
    ecowalker_sweep::heatmap::draw_png(&maps, &sweep.name, &a.png)
        .with_context(|| format!("drawing {}", a.png.display()))?;
    eprintln!("wrote {}", a.png.display());
    if let Some(rrd) = &a.rrd {
        let png = std::fs::read(&a.png).with_context(|| format!("reading {}", a.png.display()))?;
        ecowalker_viewer::sweep_map::save(&maps, &png, &sweep.name, rrd)?;
        eprintln!("wrote {} (open it with: rerun {})", rrd.display(), rrd.display());
    }
    Ok(())
}

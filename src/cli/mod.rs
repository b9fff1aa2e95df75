//! Command-line parsing (clap) and the commands. Exit codes: 0 success, 1 the input has problems
//! (diagnostics, a failed run), 2 usage or IO errors.

mod bench;
mod check;
mod experiment;
mod lsp;
mod narrator;
mod replay;
mod run;
mod source;
mod view;

use clap::{Parser, Subcommand};

/// The most worker threads `--jobs` may ask for.
pub const MAX_JOBS: usize = 256;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "seqasub",
    version,
    about = "Localise objects by touch: sequential adaptive submodularity over an action hierarchy",
    after_help = "Examples:\n  seqasub run hierarchies/peg_in_hole.hier\n  seqasub check hierarchies/peg_in_hole.hier\n  seqasub parse hierarchies/hand_table.hier --emit json"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Text,
    Json,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Emit {
    Ron,
    Json,
}

#[derive(Subcommand)]
enum Command {
    /// Check hierarchy files and report every problem found
    #[command(
        after_help = "Examples:\n  seqasub check hierarchies/*.hier\n  seqasub check my.hier --format json\n\nExit status: 0 when every file is valid, 1 when any has diagnostics, 2 on usage or IO errors."
    )]
    Check {
        /// The `.hier` files to check
        #[arg(required = true)]
        files: Vec<std::path::PathBuf>,
        /// `text` renders diagnostics for people (stderr); `json` prints records for editors (stdout)
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// Write hierarchy files in the canonical layout, or check that they are
    #[command(
        after_help = "Examples:\n  seqasub fmt hierarchies/*.hier\n  seqasub fmt --check my.hier\n  seqasub fmt - < my.hier   (stdin to stdout)\n\nOne layout: items at column 0 a blank line apart, one clause a line, two spaces an indentation level, the values of `probe` and `belief` fields and trailing comments aligned. Every comment is kept, the file compiles to the same tree, and formatting twice changes nothing.\n\nEach file it changes is named on stdout (`reformatted FILE`).\n\nExit status: 0 when every file is formatted (with --check: already was), 1 when a file has syntax errors (with --check: or would change, each listed on stdout), 2 on usage or IO errors."
    )]
    Fmt {
        /// The `.hier` files to format in place (`-`: read stdin, write stdout)
        #[arg(required = true)]
        files: Vec<std::path::PathBuf>,
        /// Change nothing: list the files that would change and exit 1 if any would
        #[arg(long)]
        check: bool,
    },
    /// Compile a hierarchy file and print its task tree
    #[command(
        after_help = "Examples:\n  seqasub parse hierarchies/peg_in_hole.hier\n  seqasub parse hierarchies/hand_table.hier --emit json"
    )]
    Parse {
        /// The `.hier` file
        file: std::path::PathBuf,
        /// The output format of the tree
        #[arg(long, value_enum, default_value_t = Emit::Ron)]
        emit: Emit,
    },
    /// Run a hierarchy with SeqASUB against a contact backend
    #[command(
        after_help = "Examples:\n  seqasub run hierarchies/peg_in_hole.hier\n  seqasub run hierarchies/hand_table.hier --truth z=0.7 --seed 3 --format json\n  seqasub run hierarchies/peg_in_hole.hier --log run.jsonl --quiet\n  seqasub run hierarchies/peg_in_hole.hier --backend replay --replay run.jsonl\n\nExit status: 0 when the run completed, 1 when the file has diagnostics or the run failed, 2 on usage or IO errors."
    )]
    Run(run::RunArgs),
    /// Re-check a run log: replay its observations and compare every decision
    #[command(
        after_help = "Examples:\n  seqasub run hierarchies/peg_in_hole.hier --log run.jsonl --quiet\n  seqasub replay run.jsonl\n  seqasub replay run.jsonl --file hierarchies/peg_in_hole.hier\n\nExit status: 0 when the replay is identical, 1 when it diverged, 2 on usage or IO errors."
    )]
    Replay(replay::ReplayArgs),
    /// Write a run log as one self-contained HTML page: the world, a step slider, the belief, the task tree
    #[command(
        after_help = "Examples:\n  seqasub run hierarchies/peg_in_hole.hier --log run.jsonl --quiet\n  seqasub view run.jsonl            (writes run.html)\n  seqasub view run.jsonl -o page.html\n\nThe log is run again against its own observations to recover the hypotheses of every step; a log that does not replay with this seqasub is shown without them. The page needs no network: open it in any browser, `#step=N` in its address opens step N, the arrow keys move.\n\nExit status: 0 when the page was written, 1 when the log is refused, 2 on usage or IO errors."
    )]
    View(view::ViewArgs),
    /// A language server over stdio, for editors (diagnostics, hover, definition, completion, formatting)
    #[command(
        after_help = "Started by an editor, not by hand: it speaks the Language Server Protocol (JSON-RPC) on stdin and stdout. editors/vscode/ is an extension that starts it.\n\nExit status: 0 after the editor's shutdown and exit, 1 on a protocol error."
    )]
    Lsp,
    /// Time the kernels of a run: prediction, information gain, belief update, whole run
    #[command(
        after_help = "Examples:\n  seqasub bench hierarchies/peg_in_hole.hier\n  seqasub bench hierarchies/peg_in_hole.hier --particles 10000 --actions 1000 --jobs 2 --format json"
    )]
    Bench(bench::BenchArgs),
    /// Compare policies over many simulated runs: CSV, a summary table and SVG figures
    #[command(
        after_help = "Examples:\n  seqasub experiment hierarchies/peg_in_hole.hier --policies hierarchical,flat --runs 20 --out results\n  seqasub experiment hierarchies/hand_table.hier --policies hierarchical,pomdp-qmdp,dual-execution --out hand\n  seqasub experiment hierarchies/peg_in_hole.hier --out part1 --shard 1/2   (then: seqasub experiment merge part1 part2 --out results)\n\nExit status: 0 when every run completed, 1 when the file has diagnostics or a run failed, 2 on usage or IO errors."
    )]
    Experiment(experiment::ExperimentArgs),
}

pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match cli.command {
        Command::Check { files, format } => check::check(&files, format),
        Command::Parse { file, emit } => check::parse(&file, emit),
        Command::Fmt { files, check } => check::fmt(&files, check),
        Command::Run(args) => run::run(&args),
        Command::Replay(args) => replay::replay(&args),
        Command::View(args) => view::view(&args),
        Command::Lsp => lsp::lsp(),
        Command::Bench(args) => bench::bench(&args),
        Command::Experiment(args) => experiment::experiment(&args),
    }
}

//! `seqasub view LOG [-o FILE.html]`: one self-contained HTML page of a run (scripts, styles and
//! data inline; no network). The log is run again against its own observations (as `replay` does)
//! to recover what it does not record: a weighted sample of the hypotheses after every step and
//! the geometry of every selection's candidates. The page draws the world from above and from the
//! side, a step slider (arrow keys, `#step=N`), each parameter's mean and standard deviation
//! against the step, and the task tree's states with the higher-level scores.

use super::replay::rebuild;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct ViewArgs {
    /// The run log (JSON Lines) to show
    pub log: PathBuf,
    /// Where to write the page (default: the log's path with `.html`)
    #[arg(short = 'o', long = "output")]
    pub output: Option<PathBuf>,
}

pub fn view(args: &ViewArgs) -> ExitCode {
    let rebuilt = match rebuild(&args.log, None) {
        Ok(r) => r,
        Err(code) => return code,
    };
    let viewed = match seqasub::view::page_of(&rebuilt) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(1);
        }
    };
    let out = args.output.clone().unwrap_or_else(|| args.log.with_extension("html"));
    if let Err(e) = std::fs::write(&out, &viewed.html) {
        eprintln!("error: cannot write `{}`: {e}", out.display());
        return ExitCode::from(2);
    }
    println!(
        "wrote `{}`: {} step{} of `{}`",
        out.display(),
        viewed.steps,
        if viewed.steps == 1 { "" } else { "s" },
        viewed.file
    );
    if let Some(n) = &viewed.notice {
        eprintln!("note: {n}");
    }
    ExitCode::SUCCESS
}

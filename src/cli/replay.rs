//! `seqasub replay LOG`: re-check a run log on its own. The hierarchy is recompiled from the source
//! recorded in the log's header (and must give the recorded tree), or from `--file`, whose hash must
//! match; the interpreter runs against the recorded observations and every event it emits must
//! equal the recorded one (`seqasub::reopen`, the checks every front end shares).

use super::source;
use seqasub::files::Disk;
use seqasub::reopen::{self, LogError, Reopened};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct ReplayArgs {
    /// The run log (JSON Lines) to re-check
    pub log: PathBuf,
    /// Compile this hierarchy file instead of using the tree in the log's header
    #[arg(long)]
    pub file: Option<PathBuf>,
}

/// Print a log's refusal to stderr and give its exit code.
pub fn report(error: &LogError) -> ExitCode {
    eprint!("{}", error.render(source::colour()));
    ExitCode::from(error.status())
}

/// Open a log on the disk and rebuild what ran it; a refusal is printed, with the exit code to
/// end on.
pub fn rebuild(log: &std::path::Path, file: Option<&std::path::Path>) -> Result<Reopened, ExitCode> {
    reopen::open(&Disk, log, file).map_err(|e| report(&e))
}

pub fn replay(args: &ReplayArgs) -> ExitCode {
    let verified = rebuild(&args.log, args.file.as_deref()).and_then(|r| r.verify().map_err(|e| report(&e)));
    match verified {
        Ok(v) => {
            println!(
                "identical: {} events, {} step{} replayed from `{}`",
                v.events,
                v.steps,
                if v.steps == 1 { "" } else { "s" },
                args.log.display()
            );
            ExitCode::SUCCESS
        }
        Err(code) => code,
    }
}

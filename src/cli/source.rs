//! Reading a hierarchy file and compiling it, with IO errors and diagnostics reported the same
//! way by every command.

use seqasub::TaskTree;
use seqasub::diagnostics::Diagnostic;
use std::io::IsTerminal;
use std::path::Path;

pub use seqasub::files::MAX_LOG_BYTES;
use seqasub::files::{Disk, Files, MAX_FILE_BYTES};
pub use seqasub::load::LoadError as SourceError;

/// Read a hierarchy file as UTF-8 text, with a message naming the file on failure.
pub fn read(path: &Path) -> Result<String, String> {
    read_limited(path, MAX_FILE_BYTES, "a hierarchy file")
}

/// Read a file of at most `limit` bytes as UTF-8 text (`seqasub::files::Disk`: at most
/// `limit + 1` bytes are ever read, a pipe or `/dev/zero` included).
pub fn read_limited(path: &Path, limit: u64, what: &str) -> Result<String, String> {
    Disk.read_text(path, limit, what).map_err(|e| format!("error: {e}"))
}

/// Read a hierarchy from stdin: at most `MAX_FILE_BYTES`, UTF-8.
pub fn read_stdin() -> Result<String, String> {
    let bytes = seqasub::files::read_limited(std::io::stdin(), MAX_FILE_BYTES, "stdin", "a hierarchy file").map_err(
        |e| match e.kind {
            seqasub::files::FileErrorKind::TooLarge { .. } => {
                format!("error: stdin is over {} MiB", MAX_FILE_BYTES >> 20)
            }
            _ => format!("error: cannot read stdin: {e}"),
        },
    )?;
    seqasub::files::text(bytes, "<stdin>").map_err(|e| format!("error: {e}"))
}

/// Read and compile a hierarchy file with its meshes (`seqasub::load::load` on the disk).
pub fn load(path: &Path) -> Result<(String, TaskTree), SourceError> {
    seqasub::load::load(&Disk, path).map(|loaded| (loaded.text, loaded.tree))
}

/// Attach the meshes of `tree`, read below the directory of the file at `hier`.
pub fn load_meshes(tree: &mut TaskTree, hier: &Path) -> Result<(), Vec<Diagnostic>> {
    seqasub::load::attach_meshes(&Disk, tree, seqasub::load::directory_of(hier))
}

/// Whether stderr wants colour.
pub fn colour() -> bool {
    std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none()
}

/// Print a load error to stderr and give its exit code.
pub fn report(error: &SourceError) -> u8 {
    eprint!("{}", error.render(colour()));
    match error {
        SourceError::File(_) => 2,
        _ => 1,
    }
}

/// A `--particles` value within the documented limit, or the message saying why not.
pub fn check_particles(particles: usize) -> Result<usize, String> {
    if particles == 0 || particles as u64 > seqasub_lang::MAX_PARTICLES {
        return Err(format!(
            "error: `--particles {particles}` must be between 1 and {}",
            seqasub_lang::MAX_PARTICLES
        ));
    }
    Ok(particles)
}

/// A length or angle as the command line takes it: SI, or with `m`, `cm`, `mm`, `deg`, `rad`.
pub fn parse_quantity(text: &str) -> Option<f64> {
    seqasub::tree::parse_dimensioned(text).map(|(v, _)| v)
}

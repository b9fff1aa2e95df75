//! Reading a hierarchy file and compiling it, with IO errors and diagnostics reported the same
//! way by every command.

use seqasub::TaskTree;
use seqasub::diagnostics::{Diagnostic, render};
use std::io::IsTerminal;
use std::path::Path;

/// Why a file could not be compiled.
pub enum SourceError {
    /// The file could not be read: a usage or IO error (exit 2).
    Io(String),
    /// The file has diagnostics (exit 1).
    Diagnostics {
        name: String,
        text: String,
        diagnostics: Vec<Diagnostic>,
    },
}

/// Read a file as UTF-8 text, with a message naming the file on failure.
pub fn read(path: &Path) -> Result<String, String> {
    let name = path.display();
    if path.is_dir() {
        return Err(format!("error: `{name}` is a directory, not a hierarchy file"));
    }
    let bytes = std::fs::read(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => format!("error: cannot read `{name}`: no such file"),
        _ => format!("error: cannot read `{name}`: {e}"),
    })?;
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "error: `{name}` is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )
    })
}

pub fn load(path: &Path) -> Result<(String, TaskTree), SourceError> {
    let text = read(path).map_err(SourceError::Io)?;
    match seqasub::compile(&text) {
        Ok(tree) => Ok((text, tree)),
        Err(diagnostics) => Err(SourceError::Diagnostics {
            name: path.display().to_string(),
            text,
            diagnostics: diagnostics.into_diagnostics(),
        }),
    }
}

/// Whether stderr wants colour.
pub fn colour() -> bool {
    std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none()
}

/// Print a load error to stderr and give its exit code.
pub fn report(error: &SourceError) -> u8 {
    match error {
        SourceError::Io(message) => {
            eprintln!("{message}");
            2
        }
        SourceError::Diagnostics {
            name,
            text,
            diagnostics,
        } => {
            eprint!("{}", render(diagnostics, name, text, colour()));
            let n = diagnostics.len();
            eprintln!("error: `{name}` has {n} problem{}", if n == 1 { "" } else { "s" });
            1
        }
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
    let split = text.find(|c: char| c.is_ascii_alphabetic()).unwrap_or(text.len());
    let (number, unit) = text.split_at(split);
    let value: f64 = number.trim().parse().ok()?;
    let factor = match unit.trim() {
        "" | "m" | "rad" => 1.0,
        "cm" => 0.01,
        "mm" => 0.001,
        "deg" => std::f64::consts::PI / 180.0,
        _ => return None,
    };
    let v = value * factor;
    v.is_finite().then_some(v)
}

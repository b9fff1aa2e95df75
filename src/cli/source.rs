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
        /// Found beyond the ones kept (`seqasub_lang::MAX_DIAGNOSTICS`).
        omitted: usize,
    },
}

/// The largest hierarchy file seqasub reads (the shipped ones are a few KiB).
pub const MAX_FILE_BYTES: u64 = 8 << 20;
/// The largest run log seqasub reads (a run of 100 000 actions writes about 200 MiB).
pub const MAX_LOG_BYTES: u64 = 256 << 20;

/// Read a hierarchy file as UTF-8 text, with a message naming the file on failure.
pub fn read(path: &Path) -> Result<String, String> {
    read_limited(path, MAX_FILE_BYTES, "a hierarchy file")
}

/// Read a file of at most `limit` bytes as UTF-8 text. The size is checked before reading when the
/// file has one, and while reading otherwise (a pipe, `/dev/zero`): at most `limit + 1` bytes are
/// ever read.
pub fn read_limited(path: &Path, limit: u64, what: &str) -> Result<String, String> {
    let bytes = read_bytes(path, limit, what)?;
    text(bytes, &path.display().to_string())
}

/// UTF-8 text, or the message naming where it is not.
fn text(bytes: Vec<u8>, name: &str) -> Result<String, String> {
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "error: `{name}` is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )
    })
}

/// Read a hierarchy from stdin: at most `MAX_FILE_BYTES`, UTF-8.
pub fn read_stdin() -> Result<String, String> {
    use std::io::Read;
    let mut bytes = Vec::new();
    std::io::stdin()
        .take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("error: cannot read stdin: {e}"))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(format!("error: stdin is over {} MiB", MAX_FILE_BYTES >> 20));
    }
    text(bytes, "<stdin>")
}

/// Read a file of at most `limit` bytes (`read_limited`, without the text check).
pub fn read_bytes(path: &Path, limit: u64, what: &str) -> Result<Vec<u8>, String> {
    use std::io::Read;
    let name = path.display();
    if path.is_dir() {
        return Err(format!("error: `{name}` is a directory, not {what}"));
    }
    let cannot = |e: std::io::Error| match e.kind() {
        std::io::ErrorKind::NotFound => format!("error: cannot read `{name}`: no such file"),
        _ => format!("error: cannot read `{name}`: {e}"),
    };
    let file = std::fs::File::open(path).map_err(cannot)?;
    let too_large = || {
        format!(
            "error: `{name}` is larger than {} MiB, the most seqasub reads as {what}",
            limit >> 20
        )
    };
    if file.metadata().map_err(cannot)?.len() > limit {
        return Err(too_large());
    }
    let mut bytes = Vec::new();
    file.take(limit + 1).read_to_end(&mut bytes).map_err(cannot)?;
    if bytes.len() as u64 > limit {
        return Err(too_large());
    }
    Ok(bytes)
}

/// Read and compile a hierarchy file, then read the mesh files it refers to (below its
/// directory) and attach them.
pub fn load(path: &Path) -> Result<(String, TaskTree), SourceError> {
    let text = read(path).map_err(SourceError::Io)?;
    let diagnostics = |text: String, omitted: usize, diagnostics: Vec<Diagnostic>| SourceError::Diagnostics {
        name: path.display().to_string(),
        text,
        omitted,
        diagnostics,
    };
    let mut tree = match seqasub::compile(&text) {
        Ok(tree) => tree,
        Err(error) => return Err(diagnostics(text, error.omitted(), error.into_diagnostics())),
    };
    if let Err(found) = load_meshes(&mut tree, path) {
        return Err(diagnostics(text, 0, found));
    }
    Ok((text, tree))
}

/// Attach the meshes of `tree`, read relative to the directory of the file at `hier`.
pub fn load_meshes(tree: &mut TaskTree, hier: &Path) -> Result<(), Vec<Diagnostic>> {
    let base = hier.parent().unwrap_or(Path::new(""));
    seqasub::mesh::load_assets(tree, |asset| {
        let file = base.join(&asset.path);
        read_bytes(&file, seqasub::mesh::MAX_MESH_BYTES, "a mesh file").map_err(|e| {
            // The diagnostic names the path as written; say where it was looked for.
            let e = e.trim_start_matches("error: ");
            e.to_string()
        })
    })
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
            omitted,
        } => {
            eprint!("{}", render(diagnostics, name, text, colour()));
            let n = diagnostics.len() + omitted;
            let shown = if *omitted > 0 {
                format!(" (the first {} are shown)", diagnostics.len())
            } else {
                String::new()
            };
            eprintln!(
                "error: `{name}` has {n} problem{}{shown}",
                if n == 1 { "" } else { "s" }
            );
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

/// The length of the number at the start of `text`: digits and a point, then an exponent (`e`, an
/// optional sign, digits) only if digits follow it, so that `7e-1` is a number and `7 m` is not an
/// exponent (regression: `--truth z=7e-1` read the `e` as a unit).
fn number_length(text: &str) -> usize {
    let bytes = text.as_bytes();
    let mut i = usize::from(matches!(bytes.first(), Some(b'+' | b'-')));
    while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
        i += 1;
    }
    if i < bytes.len() && matches!(bytes[i], b'e' | b'E') {
        let mut j = i + 1;
        if j < bytes.len() && matches!(bytes[j], b'+' | b'-') {
            j += 1;
        }
        if j < bytes.len() && bytes[j].is_ascii_digit() {
            while j < bytes.len() && bytes[j].is_ascii_digit() {
                j += 1;
            }
            i = j;
        }
    }
    i
}

/// A length or angle as the command line takes it: SI, or with `m`, `cm`, `mm`, `deg`, `rad`.
pub fn parse_quantity(text: &str) -> Option<f64> {
    parse_dimensioned(text).map(|(v, _)| v)
}

/// `parse_quantity`, with the dimension its unit says (`None` for a bare number).
pub fn parse_dimensioned(text: &str) -> Option<(f64, Option<seqasub::tree::Dimension>)> {
    use seqasub::tree::Dimension;
    let (number, unit) = text.trim().split_at(number_length(text.trim()));
    let value: f64 = number.trim().parse().ok()?;
    let (factor, dimension) = match unit.trim() {
        "" => (1.0, None),
        "m" => (1.0, Some(Dimension::Length)),
        "rad" => (1.0, Some(Dimension::Angle)),
        "cm" => (0.01, Some(Dimension::Length)),
        "mm" => (0.001, Some(Dimension::Length)),
        "deg" => (std::f64::consts::PI / 180.0, Some(Dimension::Angle)),
        _ => return None,
    };
    let v = value * factor;
    v.is_finite().then_some((v, dimension))
}

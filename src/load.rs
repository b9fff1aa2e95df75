//! Reading a hierarchy with its meshes, the same way for every front end.
//!
//! [`load`] reads a `.hier` file through a [`Files`] (at most [`MAX_FILE_BYTES`], UTF-8),
//! compiles it, and attaches every mesh it names, read below the file's directory by
//! [`Files::read_below`] (at most [`crate::mesh::MAX_MESH_BYTES`] each). [`compile_at`] does the
//! same for text already in memory (an editor's buffer, a Python string, a log's recorded
//! source). A failure is a [`LoadError`]: the file could not be read, or its diagnostics.

use crate::files::{FileError, Files, MAX_FILE_BYTES};
use seqasub_lang::{Diagnostic, TaskTree};
use std::path::Path;

/// A hierarchy read, compiled, with its meshes attached.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The file's text, as read.
    pub text: String,
    /// The compiled tree, its meshes attached.
    pub tree: TaskTree,
}

/// Why a hierarchy could not be loaded.
#[derive(Clone, Debug)]
pub enum LoadError {
    /// The file could not be read (a usage or IO error: the command line exits 2).
    File(FileError),
    /// The file has diagnostics, its meshes' included (the command line exits 1).
    Diagnostics {
        /// The file's name, as given.
        name: String,
        /// Its text, for rendering the diagnostics.
        text: String,
        /// What was found (at most `seqasub_lang::MAX_DIAGNOSTICS`).
        diagnostics: Vec<Diagnostic>,
        /// Found beyond the ones kept.
        omitted: usize,
    },
}

impl LoadError {
    /// What `seqasub check` prints for it: the diagnostics drawn with their source (plain, or in
    /// colour for a terminal; one line each without the `fancy` feature) and the summary line,
    /// or the file's message.
    pub fn render(&self, colour: bool) -> String {
        match self {
            LoadError::File(e) => format!("error: {e}\n"),
            LoadError::Diagnostics {
                name,
                text,
                diagnostics,
                omitted,
            } => {
                let n = diagnostics.len() + omitted;
                let shown = if *omitted > 0 {
                    format!(" (the first {} are shown)", diagnostics.len())
                } else {
                    String::new()
                };
                format!(
                    "{}error: `{name}` has {n} problem{}{shown}\n",
                    drawn(diagnostics, name, text, colour),
                    if n == 1 { "" } else { "s" }
                )
            }
        }
    }
}

/// Diagnostics drawn with their source (miette, with the `fancy` feature), else one
/// `name:line:column: message` line each with its help.
#[cfg(feature = "fancy")]
fn drawn(diagnostics: &[Diagnostic], name: &str, text: &str, colour: bool) -> String {
    seqasub_lang::diagnostics::render(diagnostics, name, text, colour)
}

#[cfg(not(feature = "fancy"))]
fn drawn(diagnostics: &[Diagnostic], name: &str, text: &str, _colour: bool) -> String {
    let error = seqasub_lang::CompileError::from_diagnostics(diagnostics.to_vec(), text).with_name(name);
    format!("{error}\n")
}

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.render(false).trim_end())
    }
}

impl std::error::Error for LoadError {}

/// Read the hierarchy at `path` and compile it, its meshes read below its directory.
pub fn load(files: &dyn Files, path: &Path) -> Result<Loaded, LoadError> {
    let text = files
        .read_text(path, MAX_FILE_BYTES, "a hierarchy file")
        .map_err(LoadError::File)?;
    let name = path.display().to_string();
    let tree = compile_at(files, &text, &name, directory_of(path))?;
    Ok(Loaded { text, tree })
}

/// The directory a hierarchy at `path` reads its meshes below.
pub fn directory_of(path: &Path) -> &Path {
    path.parent().unwrap_or(Path::new(""))
}

/// Compile `text` (named `name` in diagnostics) and attach its meshes, read below `directory`.
pub fn compile_at(files: &dyn Files, text: &str, name: &str, directory: &Path) -> Result<TaskTree, LoadError> {
    let diagnostics = |omitted: usize, diagnostics: Vec<Diagnostic>| LoadError::Diagnostics {
        name: name.to_string(),
        text: text.to_string(),
        omitted,
        diagnostics,
    };
    let mut tree = match seqasub_lang::compile(text) {
        Ok(tree) => tree,
        Err(error) => return Err(diagnostics(error.omitted(), error.into_diagnostics())),
    };
    attach_meshes(files, &mut tree, directory).map_err(|found| diagnostics(0, found))?;
    check_constraints(&tree).map_err(|found| diagnostics(0, found))?;
    Ok(tree)
}

/// Check that the prior truncated to the world's constraints (`where ...`) can be drawn by
/// rejection: of 10 000 draws from the prior within its bounds (a fixed seed, so the same file
/// gets the same answer), at least 1 % meet every constraint together. Each constraint that fails on its own is a `seqasub::constraint_rarely_holds`
/// diagnostic; when each holds often enough but not all together, the last one is.
pub fn check_constraints(tree: &TaskTree) -> Result<(), Vec<Diagnostic>> {
    use crate::belief::{Belief, CONSTRAINT_DRAWS, MIN_ADMISSIBLE_FRACTION};
    use rand::SeedableRng;
    if tree.constraints.is_empty() {
        return Ok(());
    }
    let unconstrained = TaskTree {
        constraints: Vec::new(),
        ..tree.clone()
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x5eed_c0de);
    let draws = Belief::from_prior(&unconstrained, CONSTRAINT_DRAWS, &mut rng);
    let needed = (CONSTRAINT_DRAWS as f64 * MIN_ADMISSIBLE_FRACTION).ceil() as usize;
    let held = |c: &seqasub_lang::tree::Constraint| (0..draws.len()).filter(|&i| c.holds(draws.particle(i))).count();
    let mut found: Vec<Diagnostic> = tree
        .constraints
        .iter()
        .filter_map(|c| {
            let n = held(c);
            (n < needed).then(|| Diagnostic::constraint_rarely_holds(c, n, CONSTRAINT_DRAWS, needed))
        })
        .collect();
    if found.is_empty() {
        let all = (0..draws.len())
            .filter(|&i| tree.violated(draws.particle(i)).is_none())
            .count();
        if all < needed
            && let Some(last) = tree.constraints.last()
        {
            let together = seqasub_lang::tree::Constraint {
                text: tree
                    .constraints
                    .iter()
                    .map(|c| c.text.as_str())
                    .collect::<Vec<_>>()
                    .join(" and "),
                ..last.clone()
            };
            found.push(Diagnostic::constraint_rarely_holds(
                &together,
                all,
                CONSTRAINT_DRAWS,
                needed,
            ));
        }
    }
    if found.is_empty() { Ok(()) } else { Err(found) }
}

/// Attach the meshes of `tree`, read below `directory`; every file that cannot be used is a
/// `seqasub::asset_unusable` diagnostic on its path.
pub fn attach_meshes(files: &dyn Files, tree: &mut TaskTree, directory: &Path) -> Result<(), Vec<Diagnostic>> {
    crate::mesh::load_assets(tree, |asset| {
        files
            .read_below(directory, &asset.path, crate::mesh::MAX_MESH_BYTES, "a mesh file")
            .map_err(|e| e.to_string())
    })
}

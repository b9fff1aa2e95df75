//! File access for every front end: the one place the engine's library reads a file.
//!
//! A front end (the command line, Python, the language server, a test) hands the loaders of
//! `seqasub::load` and `seqasub::reopen` an implementation of [`Files`]. [`Disk`] reads the real file system under the
//! limits below: at most `limit` bytes are ever read (a pipe or `/dev/zero` included), and a file
//! named by a hierarchy (a mesh) must be a relative path without `..`, must stay below the
//! hierarchy's directory once every symbolic link is resolved, and must end at a regular file.
//! [`InMemory`] serves the same rules from a map of paths to bytes, for tests and editors.
//!
//! Every refusal is a [`FileError`], whose `Display` is the message the command line prints after
//! `error: ` and Python raises.

use std::collections::BTreeMap;
use std::fmt;
use std::io::Read;
use std::path::{Component, Path, PathBuf};

/// The largest hierarchy file seqasub reads (the shipped ones are a few KiB).
pub const MAX_FILE_BYTES: u64 = 8 << 20;
/// The largest run log, calibration report or experiment file seqasub reads (a run of 100 000
/// actions writes about 200 MiB of log).
pub const MAX_LOG_BYTES: u64 = 256 << 20;

/// Why a file could not be read. `path` is the path as the caller or the hierarchy gave it.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct FileError {
    /// The file, as it was named.
    pub path: String,
    /// What went wrong.
    pub kind: FileErrorKind,
}

/// The kinds of [`FileError`].
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum FileErrorKind {
    /// There is no such file (or a link leads nowhere).
    NotFound,
    /// The path names a directory; `what` says what was expected ("a hierarchy file").
    Directory {
        /// What the file was to be.
        what: String,
    },
    /// More than `limit` bytes; `what` says what the file was read as.
    TooLarge {
        /// The most bytes read as `what`.
        limit: u64,
        /// What the file was read as.
        what: String,
    },
    /// The bytes are not UTF-8; the first invalid byte is at `offset`.
    NotText {
        /// The byte offset of the first invalid byte.
        offset: usize,
    },
    /// A file named by a hierarchy is absolute or climbs with `..`.
    NotRelative,
    /// A file named by a hierarchy resolves (through a symbolic link) to `target`, outside the
    /// hierarchy's directory `directory`.
    Outside {
        /// Where the link leads.
        target: String,
        /// The hierarchy's directory, resolved.
        directory: String,
    },
    /// A file named by a hierarchy resolves to `target`, which is not a regular file (a device,
    /// a pipe, a socket).
    NotRegular {
        /// Where the path leads, when it is a link.
        target: Option<String>,
    },
    /// Any other error of the operating system.
    Other(String),
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = &self.path;
        match &self.kind {
            FileErrorKind::NotFound => write!(f, "cannot read `{name}`: no such file"),
            FileErrorKind::Directory { what } => write!(f, "`{name}` is a directory, not {what}"),
            FileErrorKind::TooLarge { limit, what } => write!(
                f,
                "`{name}` is larger than {} MiB, the most seqasub reads as {what}",
                limit >> 20
            ),
            FileErrorKind::NotText { offset } => {
                write!(f, "`{name}` is not UTF-8 text (invalid byte at offset {offset})")
            }
            FileErrorKind::NotRelative => write!(
                f,
                "`{name}` is not a relative path below the hierarchy file's directory (an absolute path or `..`)"
            ),
            FileErrorKind::Outside { target, directory } => write!(
                f,
                "`{name}` is a link to `{target}`, outside the hierarchy file's directory `{directory}`"
            ),
            FileErrorKind::NotRegular { target: Some(target) } => {
                write!(f, "`{name}` leads to `{target}`, which is not a regular file")
            }
            FileErrorKind::NotRegular { target: None } => write!(f, "`{name}` is not a regular file"),
            FileErrorKind::Other(e) => write!(f, "cannot read `{name}`: {e}"),
        }
    }
}

impl std::error::Error for FileError {}

impl FileError {
    fn new(path: impl fmt::Display, kind: FileErrorKind) -> FileError {
        FileError {
            path: path.to_string(),
            kind,
        }
    }
}

/// Where the loaders read files from.
pub trait Files {
    /// The bytes of the file at `path` (a hierarchy, a log, a report named by the user), at most
    /// `limit` of them; `what` names the kind of file in messages ("a hierarchy file").
    fn read(&self, path: &Path, limit: u64, what: &str) -> Result<Vec<u8>, FileError>;

    /// The bytes of `relative`, a file a hierarchy in `directory` names (a mesh), at most
    /// `limit` of them. Refused when `relative` is absolute or has `..`, when it leaves
    /// `directory` (through a link included), or when it does not end at a regular file.
    fn read_below(&self, directory: &Path, relative: &str, limit: u64, what: &str) -> Result<Vec<u8>, FileError>;

    /// [`Files::read`] as UTF-8 text.
    fn read_text(&self, path: &Path, limit: u64, what: &str) -> Result<String, FileError> {
        let bytes = self.read(path, limit, what)?;
        text(bytes, &path.display().to_string())
    }
}

/// UTF-8 text, or the error naming the first invalid byte.
pub fn text(bytes: Vec<u8>, name: &str) -> Result<String, FileError> {
    String::from_utf8(bytes).map_err(|e| {
        FileError::new(
            name,
            FileErrorKind::NotText {
                offset: e.utf8_error().valid_up_to(),
            },
        )
    })
}

/// At most `limit` bytes of `reader` (`limit + 1` read at the most), or `TooLarge` for `name`.
pub fn read_limited(reader: impl Read, limit: u64, name: &str, what: &str) -> Result<Vec<u8>, FileError> {
    let mut bytes = Vec::new();
    reader
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| FileError::new(name, FileErrorKind::Other(e.to_string())))?;
    if bytes.len() as u64 > limit {
        return Err(too_large(name, limit, what));
    }
    Ok(bytes)
}

fn too_large(name: &str, limit: u64, what: &str) -> FileError {
    FileError::new(
        name,
        FileErrorKind::TooLarge {
            limit,
            what: what.to_string(),
        },
    )
}

/// Whether `relative` is a plain relative path: no root, no drive, no `..`.
fn is_plain_relative(relative: &str) -> bool {
    let path = Path::new(relative);
    !relative.is_empty()
        && path
            .components()
            .all(|c| matches!(c, Component::Normal(_) | Component::CurDir))
}

/// The real file system.
#[derive(Clone, Copy, Debug, Default)]
pub struct Disk;

impl Disk {
    fn error(path: &Path, e: &std::io::Error) -> FileError {
        let kind = match e.kind() {
            std::io::ErrorKind::NotFound => FileErrorKind::NotFound,
            _ => FileErrorKind::Other(e.to_string()),
        };
        FileError::new(path.display(), kind)
    }

    /// Read an opened file: its stated size checked first when it has one, then at most
    /// `limit + 1` bytes read.
    fn read_open(file: std::fs::File, name: &Path, limit: u64, what: &str) -> Result<Vec<u8>, FileError> {
        let shown = name.display().to_string();
        if file.metadata().map_err(|e| Disk::error(name, &e))?.len() > limit {
            return Err(too_large(&shown, limit, what));
        }
        read_limited(file, limit, &shown, what)
    }
}

impl Files for Disk {
    fn read(&self, path: &Path, limit: u64, what: &str) -> Result<Vec<u8>, FileError> {
        if path.is_dir() {
            return Err(FileError::new(
                path.display(),
                FileErrorKind::Directory { what: what.to_string() },
            ));
        }
        let file = std::fs::File::open(path).map_err(|e| Disk::error(path, &e))?;
        Disk::read_open(file, path, limit, what)
    }

    fn read_below(&self, directory: &Path, relative: &str, limit: u64, what: &str) -> Result<Vec<u8>, FileError> {
        let directory = if directory.as_os_str().is_empty() {
            Path::new(".")
        } else {
            directory
        };
        let joined = directory.join(relative);
        if !is_plain_relative(relative) {
            return Err(FileError::new(relative, FileErrorKind::NotRelative));
        }
        let base = std::fs::canonicalize(directory).map_err(|e| Disk::error(directory, &e))?;
        let target = std::fs::canonicalize(&joined).map_err(|e| Disk::error(&joined, &e))?;
        let named = joined.display().to_string();
        if !target.starts_with(&base) {
            return Err(FileError::new(
                &named,
                FileErrorKind::Outside {
                    target: target.display().to_string(),
                    directory: base.display().to_string(),
                },
            ));
        }
        let linked = std::fs::symlink_metadata(&joined).is_ok_and(|m| m.file_type().is_symlink());
        let not_regular = || {
            FileError::new(
                &named,
                FileErrorKind::NotRegular {
                    target: linked.then(|| target.display().to_string()),
                },
            )
        };
        // What the path is, before opening it (opening a named pipe would wait for a writer),
        // and again of the opened file (a link swapped in between cannot make it a device).
        let metadata = std::fs::metadata(&target).map_err(|e| Disk::error(&joined, &e))?;
        if metadata.is_dir() {
            return Err(FileError::new(
                &named,
                FileErrorKind::Directory { what: what.to_string() },
            ));
        }
        if !metadata.is_file() {
            return Err(not_regular());
        }
        let file = std::fs::File::open(&target).map_err(|e| Disk::error(&joined, &e))?;
        let regular = file.metadata().map_err(|e| Disk::error(&joined, &e))?.is_file();
        if !regular {
            return Err(not_regular());
        }
        Disk::read_open(file, &joined, limit, what)
    }
}

/// Files held in memory, by path: for tests, editors and embedders that have no file system.
/// The same limits and the same rules for files a hierarchy names apply.
#[derive(Clone, Debug, Default)]
pub struct InMemory {
    files: BTreeMap<PathBuf, Vec<u8>>,
}

impl InMemory {
    /// No files.
    pub fn new() -> InMemory {
        InMemory::default()
    }

    /// Add (or replace) the file at `path`.
    pub fn insert(&mut self, path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) -> &mut InMemory {
        self.files.insert(normal(&path.into()), bytes.into());
        self
    }

    /// With the file at `path` added.
    pub fn with(mut self, path: impl Into<PathBuf>, bytes: impl Into<Vec<u8>>) -> InMemory {
        self.insert(path, bytes);
        self
    }
}

/// A path without `.` components, so that `./a/b` and `a/b` are one file.
fn normal(path: &Path) -> PathBuf {
    path.components().filter(|c| !matches!(c, Component::CurDir)).collect()
}

impl Files for InMemory {
    fn read(&self, path: &Path, limit: u64, what: &str) -> Result<Vec<u8>, FileError> {
        let name = path.display().to_string();
        let key = normal(path);
        match self.files.get(&key) {
            Some(bytes) if bytes.len() as u64 > limit => Err(too_large(&name, limit, what)),
            Some(bytes) => Ok(bytes.clone()),
            None if self.files.keys().any(|k| k.starts_with(&key) && k != &key) => Err(FileError::new(
                name,
                FileErrorKind::Directory { what: what.to_string() },
            )),
            None => Err(FileError::new(name, FileErrorKind::NotFound)),
        }
    }

    fn read_below(&self, directory: &Path, relative: &str, limit: u64, what: &str) -> Result<Vec<u8>, FileError> {
        if !is_plain_relative(relative) {
            return Err(FileError::new(relative, FileErrorKind::NotRelative));
        }
        self.read(&directory.join(relative), limit, what)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_plain_relative_paths_are_below_a_directory() {
        for ok in ["a.obj", "assets/a.obj", "./a.obj"] {
            assert!(is_plain_relative(ok), "{ok}");
        }
        for bad in ["", "/etc/passwd", "../a.obj", "assets/../../a.obj", "a/.."] {
            assert!(!is_plain_relative(bad), "{bad}");
        }
    }

    #[test]
    fn memory_files_keep_the_limits_and_the_rules() {
        let files = InMemory::new()
            .with("dir/a.hier", "x".repeat(10))
            .with("dir/m/b.obj", "v");
        assert_eq!(
            files.read(Path::new("./dir/a.hier"), 10, "a file").map(|b| b.len()),
            Ok(10)
        );
        let large = files
            .read(Path::new("dir/a.hier"), 9, "a hierarchy file")
            .expect_err("too large");
        assert_eq!(
            large.to_string(),
            "`dir/a.hier` is larger than 0 MiB, the most seqasub reads as a hierarchy file"
        );
        assert_eq!(
            files.read_below(Path::new("dir"), "m/b.obj", 10, "a mesh"),
            Ok(b"v".to_vec())
        );
        let up = files
            .read_below(Path::new("dir/m"), "../a.hier", 100, "a mesh")
            .expect_err("..");
        assert_eq!(up.kind, FileErrorKind::NotRelative);
        let dir = files
            .read(Path::new("dir/m"), 100, "a mesh file")
            .expect_err("a directory");
        assert_eq!(dir.to_string(), "`dir/m` is a directory, not a mesh file");
        let none = files.read(Path::new("dir/c"), 100, "a mesh file").expect_err("missing");
        assert_eq!(none.to_string(), "cannot read `dir/c`: no such file");
    }

    #[test]
    fn a_reader_is_read_to_its_limit_and_no_further() {
        let endless = std::io::repeat(0);
        let error = read_limited(endless, 1 << 20, "/dev/zero", "a run log").expect_err("endless");
        assert_eq!(
            error.to_string(),
            "`/dev/zero` is larger than 1 MiB, the most seqasub reads as a run log"
        );
        assert_eq!(read_limited(&b"abc"[..], 3, "x", "y"), Ok(b"abc".to_vec()));
    }
}

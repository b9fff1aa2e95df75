//! The names beside the indices of a written tree: a parameter or task index is written as
//! `(index, "name")` (RON) or `[index, "name"]` (JSON), so that a person can read the tree. While a
//! tree is written its [`Names`] are in scope; while one is read, every name given is checked
//! against the names of the tree read (a bare index is accepted too). In a sampler's points, where
//! `Param(k)` is the k-th quantity the sampler reads, indices stay bare. This module knows nothing
//! of the tree itself: `tree.rs` hands it the names.
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::cell::RefCell;

/// A tree's parameter and task names, in index order.
#[derive(Default)]
pub(crate) struct Names {
    pub(crate) params: Vec<String>,
    pub(crate) tasks: Vec<String>,
}

#[derive(Default)]
struct Writing {
    names: Names,
    /// Inside a sampler's points: no names.
    bare: usize,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum What {
    Param,
    Task,
}

thread_local! {
    static WRITING: RefCell<Option<Writing>> = const { RefCell::new(None) };
    static READ: RefCell<Option<Vec<(What, usize, String)>>> = const { RefCell::new(None) };
}

/// The names of a tree in scope while it is written.
pub(crate) struct WriteScope(Option<Writing>);

impl WriteScope {
    pub(crate) fn enter(names: Names) -> WriteScope {
        let writing = Writing { names, bare: 0 };
        WriteScope(WRITING.with(|w| w.replace(Some(writing))))
    }
}

impl Drop for WriteScope {
    fn drop(&mut self) {
        let previous = self.0.take();
        WRITING.with(|w| *w.borrow_mut() = previous);
    }
}

/// The names given while a tree is read, to check once it is whole.
pub(crate) struct ReadScope(Option<Vec<(What, usize, String)>>);

impl ReadScope {
    pub(crate) fn enter() -> ReadScope {
        ReadScope(READ.with(|r| r.replace(Some(Vec::new()))))
    }

    /// Every name read is the name of the tree's parameter or task at its index.
    pub(crate) fn check(self, names: &Names) -> Result<(), String> {
        let seen = READ.with(|r| r.borrow_mut().take()).unwrap_or_default();
        for (what, index, name) in seen {
            let (kind, actual) = match what {
                What::Param => ("parameter", names.params.get(index).map(String::as_str)),
                What::Task => ("task", names.tasks.get(index).map(String::as_str)),
            };
            match actual {
                Some(actual) if actual == name => {}
                Some(actual) => {
                    return Err(format!(
                        "{kind} {index} is named `{name}` here, but the tree's {kind} {index} is `{actual}`"
                    ));
                }
                // An index out of range is the validator's to report, with its place.
                None => {}
            }
        }
        Ok(())
    }
}

impl Drop for ReadScope {
    fn drop(&mut self) {
        let previous = self.0.take();
        READ.with(|r| *r.borrow_mut() = previous);
    }
}

/// Write what is inside `f` with bare indices (a sampler's points).
pub(crate) fn bare<T>(f: impl FnOnce() -> T) -> T {
    struct Restore;
    impl Drop for Restore {
        fn drop(&mut self) {
            WRITING.with(|w| {
                if let Some(w) = w.borrow_mut().as_mut() {
                    w.bare = w.bare.saturating_sub(1);
                }
            });
        }
    }
    WRITING.with(|w| {
        if let Some(w) = w.borrow_mut().as_mut() {
            w.bare += 1;
        }
    });
    let _restore = Restore;
    f()
}

fn name_of(what: What, index: usize) -> Option<String> {
    WRITING.with(|w| {
        let w = w.borrow();
        let w = w.as_ref().filter(|w| w.bare == 0)?;
        let names = match what {
            What::Param => &w.names.params,
            What::Task => &w.names.tasks,
        };
        names.get(index).cloned()
    })
}

/// An index as written: bare, or with its name.
#[derive(Deserialize)]
#[serde(untagged)]
enum Written {
    Bare(usize),
    Named(usize, String),
}

fn write_one<S: Serializer>(what: What, index: usize, s: S) -> Result<S::Ok, S::Error> {
    match name_of(what, index) {
        Some(name) => (index, name).serialize(s),
        None => index.serialize(s),
    }
}

fn read_one<'de, D: Deserializer<'de>>(what: What, d: D) -> Result<usize, D::Error> {
    let written = Written::deserialize(d).map_err(|_| D::Error::custom("an index, or an index and its name"))?;
    Ok(seen(what, written))
}

/// The index written, its name (if given) kept for the check of the tree read.
fn seen(what: What, written: Written) -> usize {
    match written {
        Written::Bare(index) => index,
        Written::Named(index, name) => {
            READ.with(|r| {
                if let Some(seen) = r.borrow_mut().as_mut() {
                    seen.push((what, index, name));
                }
            });
            index
        }
    }
}

struct One(What, usize);

impl Serialize for One {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        write_one(self.0, self.1, s)
    }
}

/// A list of indices, each with its name.
fn write_list<S: Serializer>(what: What, list: &[usize], s: S) -> Result<S::Ok, S::Error> {
    s.collect_seq(list.iter().map(|&i| One(what, i)))
}

fn read_list<'de, D: Deserializer<'de>>(what: What, d: D) -> Result<Vec<usize>, D::Error> {
    let items = Vec::<Written>::deserialize(d)
        .map_err(|_| D::Error::custom("a list of indices, each bare or with its name"))?;
    Ok(items.into_iter().map(|w| seen(what, w)).collect())
}

/// `#[serde(with = "crate::names::param")]` for one parameter index.
pub(crate) mod param {
    use super::*;
    pub(crate) fn serialize<S: Serializer>(index: &usize, s: S) -> Result<S::Ok, S::Error> {
        write_one(What::Param, *index, s)
    }
    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<usize, D::Error> {
        read_one(What::Param, d)
    }
}

/// `#[serde(with = "crate::names::params")]` for a list of parameter indices.
pub(crate) mod params {
    use super::*;
    pub(crate) fn serialize<S: Serializer>(list: &[usize], s: S) -> Result<S::Ok, S::Error> {
        write_list(What::Param, list, s)
    }
    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<usize>, D::Error> {
        read_list(What::Param, d)
    }
}

/// `#[serde(with = "crate::names::task")]` for one task index.
pub(crate) mod task {
    use super::*;
    pub(crate) fn serialize<S: Serializer>(index: &usize, s: S) -> Result<S::Ok, S::Error> {
        write_one(What::Task, *index, s)
    }
    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<usize, D::Error> {
        read_one(What::Task, d)
    }
}

/// `#[serde(with = "crate::names::tasks")]` for a list of task indices.
pub(crate) mod tasks {
    use super::*;
    pub(crate) fn serialize<S: Serializer>(list: &[usize], s: S) -> Result<S::Ok, S::Error> {
        write_list(What::Task, list, s)
    }
    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<usize>, D::Error> {
        read_list(What::Task, d)
    }
}

/// `#[serde(serialize_with = "crate::names::bare_value")]`: a value whose `Param(k)` are not
/// world parameters (a sampler's points), written with bare indices.
pub(crate) fn bare_value<T: Serialize, S: Serializer>(value: &T, s: S) -> Result<S::Ok, S::Error> {
    bare(|| value.serialize(s))
}

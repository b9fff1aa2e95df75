//! The benchmark of real objects (`benchmarks/objects/`): its files are what docs/benchmark.md
//! says they are. At least 20 objects, each with a local and a global hierarchy that compile, each
//! mesh at most 5 000 triangles, none of `random_urdfs` 500-999 (kept for checks nobody tuned
//! for), and pybullet_data's licence notice beside them. The runs themselves are `.ci/run`'s
//! subset and docs/benchmark.md's command.

mod common;

use common::{seqasub, stderr};
use std::path::Path;

const DIR: &str = "benchmarks/objects";

fn objects() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(DIR)
        .expect("benchmarks/objects")
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            e.file_name()
                .to_str()
                .and_then(|n| n.strip_suffix("_local.hier"))
                .map(str::to_string)
        })
        .collect();
    names.sort();
    names
}

#[test]
fn every_object_has_a_local_and_a_global_hierarchy_that_compile() {
    let names = objects();
    assert!(names.len() >= 20, "{} objects: {names:?}", names.len());
    for name in &names {
        for level in ["local", "global"] {
            let file = format!("{DIR}/{name}_{level}.hier");
            assert!(Path::new(&file).exists(), "{file}");
            let o = seqasub(&["check", &file]);
            assert_eq!(o.status.code(), Some(0), "{file}: {}", stderr(&o));
        }
    }
}

#[test]
fn meshes_are_small_licensed_and_not_from_the_held_out_half() {
    let mut meshes = 0;
    for entry in std::fs::read_dir(format!("{DIR}/meshes")).expect("meshes") {
        let path = entry.expect("an entry").path();
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default()
            .to_string();
        if let Some(k) = name.strip_prefix("random_") {
            let k: usize = k.parse().expect("random_NNN");
            assert!(k < 500, "{name}: random_urdfs 500-999 stay out of the shipped set");
        }
        let text = std::fs::read_to_string(&path).expect("a mesh");
        let triangles = text.lines().filter(|l| l.starts_with("f ")).count();
        assert!((1..=5000).contains(&triangles), "{name}: {triangles} triangles");
        meshes += 1;
    }
    assert!(meshes >= 20, "{meshes} meshes");
    let licence = std::fs::read_to_string(format!("{DIR}/LICENSE-pybullet_data")).expect("the licence notice");
    assert!(licence.contains("zlib"), "pybullet_data's zlib notice");
}

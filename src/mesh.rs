//! Mesh files: OBJ (read with `tobj`) and STL, ASCII or binary (read with `stl_io`), parsed from
//! bytes into triangles and attached to a compiled tree. The library never opens a file: the
//! caller hands [`load_assets`] a function that reads one (the command line reads it below the
//! `.hier` file's directory, at most [`MAX_MESH_BYTES`]).

use seqasub_lang::Diagnostic;
use seqasub_lang::tree::{Asset, MeshData, TaskTree};
use std::sync::Arc;

/// The largest mesh file seqasub reads (16 MiB).
pub const MAX_MESH_BYTES: u64 = 16 << 20;

/// The most triangles a mesh may have.
pub const MAX_TRIANGLES: usize = 200_000;

/// Read every mesh the tree refers to with `read` (the asset's path as written to the file's
/// bytes, or why it cannot be read) and attach its triangles; every file that cannot be used is a
/// `seqasub::asset_unusable` diagnostic on its path.
pub fn load_assets(
    tree: &mut TaskTree,
    mut read: impl FnMut(&Asset) -> Result<Vec<u8>, String>,
) -> Result<(), Vec<Diagnostic>> {
    let mut diagnostics = Vec::new();
    for asset in tree.assets_mut() {
        let parsed = read(asset).and_then(|bytes| parse(&asset.path, &bytes));
        match parsed {
            Ok(mesh) => asset.mesh = Some(Arc::new(mesh)),
            Err(reason) => diagnostics.push(Diagnostic::asset_unusable(asset, reason)),
        }
    }
    if diagnostics.is_empty() {
        Ok(())
    } else {
        Err(diagnostics)
    }
}

/// Parse a mesh file's bytes, by its extension (`.obj`, `.stl`), into triangles; refuse a file
/// over the limits, with a vertex that is not finite, or with no volume.
pub fn parse(path: &str, bytes: &[u8]) -> Result<MeshData, String> {
    if bytes.len() as u64 > MAX_MESH_BYTES {
        return Err(format!("it is larger than {} MiB", MAX_MESH_BYTES >> 20));
    }
    let extension = path.rsplit('.').next().unwrap_or("").to_ascii_lowercase();
    let (vertices, triangles) = match extension.as_str() {
        "obj" => parse_obj(bytes)?,
        "stl" => parse_stl(bytes)?,
        _ => return Err("its name ends in neither `.obj` nor `.stl`".into()),
    };
    check(&vertices, &triangles)?;
    Ok(MeshData::new(vertices, triangles, crate::log::fingerprint_bytes(bytes)))
}

type Triangles = (Vec<[f64; 3]>, Vec<[u32; 3]>);

fn parse_obj(bytes: &[u8]) -> Result<Triangles, String> {
    let options = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let mut reader = std::io::BufReader::new(bytes);
    // Materials are never read: a mesh file may name an .mtl file, which is ignored.
    let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| Err(tobj::LoadError::OpenFileFailed))
        .map_err(|e| format!("it is not a readable OBJ file ({e})"))?;
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let base = u32::try_from(vertices.len()).map_err(|_| "it has too many vertices".to_string())?;
        for p in m.positions.chunks_exact(3) {
            vertices.push([p[0], p[1], p[2]]);
        }
        for t in m.indices.chunks_exact(3) {
            if triangles.len() >= MAX_TRIANGLES {
                return Err(format!("it has more than {MAX_TRIANGLES} triangles"));
            }
            triangles.push([base + t[0], base + t[1], base + t[2]]);
        }
    }
    Ok((vertices, triangles))
}

fn parse_stl(bytes: &[u8]) -> Result<Triangles, String> {
    // A binary STL states its triangle count after an 80-byte header; refuse a count beyond the
    // limit before reading (an ASCII file starts with `solid` and is counted while read).
    if !bytes.starts_with(b"solid")
        && let Some(count) = bytes.get(80..84)
    {
        let count = u32::from_le_bytes([count[0], count[1], count[2], count[3]]) as usize;
        if count > MAX_TRIANGLES {
            return Err(format!("it has more than {MAX_TRIANGLES} triangles"));
        }
    }
    let mut cursor = std::io::Cursor::new(bytes);
    let mesh = stl_io::read_stl(&mut cursor).map_err(|e| format!("it is not a readable STL file ({e})"))?;
    if mesh.faces.len() > MAX_TRIANGLES {
        return Err(format!("it has more than {MAX_TRIANGLES} triangles"));
    }
    let vertices = mesh
        .vertices
        .iter()
        .map(|v| [f64::from(v.0[0]), f64::from(v.0[1]), f64::from(v.0[2])])
        .collect();
    let mut triangles = Vec::with_capacity(mesh.faces.len());
    for f in &mesh.faces {
        let index = |i: usize| u32::try_from(i).map_err(|_| "it has too many vertices".to_string());
        triangles.push([index(f.vertices[0])?, index(f.vertices[1])?, index(f.vertices[2])?]);
    }
    Ok((vertices, triangles))
}

/// The largest coordinate a mesh file's vertex may have, in its own units: far beyond any object,
/// small enough that scaled and squared it stays finite.
const MAX_VERTEX: f64 = 1e9;

/// A mesh must have triangles, finite vertices that its triangles index, and volume (not all in
/// one plane).
fn check(vertices: &[[f64; 3]], triangles: &[[u32; 3]]) -> Result<(), String> {
    if triangles.is_empty() {
        return Err("it has no triangles".into());
    }
    for (k, vertex) in vertices.iter().enumerate() {
        if let Some(v) = vertex.iter().find(|v| !v.is_finite()) {
            return Err(format!(
                "vertex {} has a coordinate that is not a finite number ({v})",
                k + 1
            ));
        }
        if let Some(v) = vertex.iter().find(|v| v.abs() > MAX_VERTEX) {
            return Err(format!(
                "vertex {} has a coordinate of {v:e}, too large: at most {MAX_VERTEX:e} in the file's units",
                k + 1
            ));
        }
    }
    if triangles.iter().flatten().any(|&i| i as usize >= vertices.len()) {
        return Err("a triangle refers to a vertex the file does not have".into());
    }
    let used: Vec<[f64; 3]> = triangles.iter().flatten().map(|&i| vertices[i as usize]).collect();
    if !seqasub_lang::tree::spans_volume(&used) {
        return Err("its triangles have no volume (all in one plane)".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const TETRAHEDRON: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

    #[test]
    fn an_obj_and_the_same_stl_give_the_same_triangles() {
        let obj = parse("t.obj", TETRAHEDRON.as_bytes()).expect("an OBJ");
        assert_eq!((obj.vertices.len(), obj.triangles.len()), (4, 4));
        let mut stl = String::from("solid t\n");
        for t in &obj.triangles {
            stl.push_str("facet normal 0 0 0\nouter loop\n");
            for &i in t {
                let v = obj.vertices[i as usize];
                stl.push_str(&format!("vertex {} {} {}\n", v[0], v[1], v[2]));
            }
            stl.push_str("endloop\nendfacet\n");
        }
        stl.push_str("endsolid t\n");
        let ascii = parse("t.STL", stl.as_bytes()).expect("an ASCII STL");
        assert_eq!(ascii.triangles.len(), 4);
        let mut binary = vec![0u8; 80];
        binary.extend_from_slice(&4u32.to_le_bytes());
        for t in &obj.triangles {
            binary.extend_from_slice(&[0u8; 12]);
            for &i in t {
                for c in obj.vertices[i as usize] {
                    binary.extend_from_slice(&(c as f32).to_le_bytes());
                }
            }
            binary.extend_from_slice(&[0u8; 2]);
        }
        let bin = parse("t.stl", &binary).expect("a binary STL");
        assert_eq!(bin.triangles.len(), 4);
        for mesh in [&ascii, &bin] {
            let mut a: Vec<[f64; 3]> = obj.vertices.clone();
            let mut b: Vec<[f64; 3]> = mesh.vertices.clone();
            a.sort_by(|x, y| x.partial_cmp(y).unwrap_or(std::cmp::Ordering::Equal));
            b.sort_by(|x, y| x.partial_cmp(y).unwrap_or(std::cmp::Ordering::Equal));
            assert_eq!(a, b);
        }
    }

    #[test]
    fn unusable_files_say_why() {
        let flat = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
        for (path, bytes, why) in [
            ("a.obj", flat.as_bytes(), "no volume"),
            ("a.obj", b"".as_slice(), "no triangles"),
            ("a.ply", TETRAHEDRON.as_bytes(), "neither"),
            ("a.stl", b"\x00\x01garbage".as_slice(), "not a readable STL"),
            (
                "a.obj",
                b"v 0 0 nan\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n".as_slice(),
                "vertex 1 has a coordinate that is not a finite number",
            ),
            // Regression (issue 33): a vertex of 1e300 was reported as "not finite".
            (
                "a.obj",
                b"v 0 0 0\nv 1 0 0\nv 0 1e300 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n".as_slice(),
                "vertex 3 has a coordinate of 1e300, too large: at most 1e9",
            ),
            ("a.obj", b"v 0 0 0\nf 1 2 3\n".as_slice(), "OBJ"),
        ] {
            let error = parse(path, bytes).expect_err(path);
            assert!(error.contains(why), "{path}: {error}");
        }
        let mut huge = vec![0u8; 80];
        huge.extend_from_slice(&(MAX_TRIANGLES as u32 + 1).to_le_bytes());
        assert!(parse("h.stl", &huge).expect_err("too many").contains("more than"));
    }
}

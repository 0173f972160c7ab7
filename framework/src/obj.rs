//! Wavefront OBJ models (RenderChimp loaded these into its scene graph), through the
//! `tobj` crate: polygons triangulated, vertices de-duplicated per (position, texcoord,
//! normal) triple (an OBJ indexes each attribute separately), normals generated when
//! the file has none, the `.mtl` diffuse colour and texture when there are.
//!
//! Everything is checked before any memory is asked for: the file is counted first
//! (its `v`, `vt`, `vn` and `f` lines, a linear scan) and what parsing and uploading it
//! will make is charged to a [`ContentBudget`] — a 256 MB file of 33 million `f 1 2 3`
//! lines is refused by its count, not parsed into gigabytes. Then every index, every
//! coordinate finite, and every `Kd` of its `.mtl` files in 0 ..= 1 (by file and line).

use crate::content_budget::{ContentBudget, BYTES_PER_INDEX, BYTES_PER_VERTEX};
use crate::input_file::read_bounded;
use crate::resources::Mesh;
use crate::{Error, Result};
use glam::{Vec2, Vec3};
use std::cell::RefCell;
use std::collections::HashMap;
use std::io::Cursor;
use std::path::{Path, PathBuf};

/// Bytes the parser keeps per face while it reads (a list of corners, with its
/// allocation) and per corner (three indices), measured on `tobj` 4.
const PARSE_BYTES_PER_FACE: u64 = 48;
const PARSE_BYTES_PER_CORNER: u64 = 24;

/// OBJ files larger than this are refused before parsing.
pub const MAX_OBJ_BYTES: u64 = 256 << 20;
/// `.mtl` files larger than this are refused.
pub const MAX_MTL_BYTES: u64 = 16 << 20;

/// One part of a model: a mesh and its material's diffuse colour.
#[derive(Clone, Debug)]
pub struct ObjPart {
    /// The object or group name in the file.
    pub name: String,
    /// Triangles with per-vertex normals and texture coordinates.
    pub mesh: Mesh,
    /// The `.mtl` diffuse colour (`Kd`), if the part has a material with one.
    pub diffuse: Option<Vec3>,
    /// The `.mtl` diffuse texture (`map_Kd`), resolved against the OBJ's folder.
    pub diffuse_texture: Option<PathBuf>,
    /// Its material's name and the `.mtl` file that defines it (for messages).
    pub material: Option<(String, PathBuf)>,
}

/// A loaded model.
#[derive(Clone, Debug)]
pub struct ObjModel {
    /// Its parts, in file order.
    pub parts: Vec<ObjPart>,
}

impl ObjModel {
    /// Triangles in all parts.
    pub fn triangles(&self) -> usize {
        self.parts.iter().map(|p| p.mesh.indices.len() / 3).sum()
    }

    /// The axis-aligned bounds of all positions (min, max).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let mut lo = Vec3::splat(f32::MAX);
        let mut hi = Vec3::splat(f32::MIN);
        for p in self.parts.iter().flat_map(|p| &p.mesh.positions) {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        (lo, hi)
    }
}

/// Loads `path`, charging what it makes to `budget` first.
pub fn load_obj(path: &Path, budget: &mut ContentBudget) -> Result<ObjModel> {
    if let Ok(meta) = std::fs::metadata(path) {
        budget.charge(path, "the file", meta.len())?;
    }
    let bytes = read_bounded(path, MAX_OBJ_BYTES, "OBJ files")?;
    parse_obj(bytes, path, budget)
}

/// What an OBJ file's lines declare, counted without parsing it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ObjCounts {
    /// `v` lines.
    pub positions: u64,
    /// `vt` lines.
    pub texcoords: u64,
    /// `vn` lines.
    pub normals: u64,
    /// `f` lines.
    pub faces: u64,
    /// Corners over all faces.
    pub corners: u64,
    /// Triangles once every face is fanned (a face of k corners gives k − 2).
    pub triangles: u64,
}

impl ObjCounts {
    /// Counts `bytes`' lines.
    pub fn of(bytes: &[u8]) -> Self {
        let mut c = ObjCounts::default();
        for line in bytes.split(|&b| b == b'\n') {
            let mut words = line
                .split(|b| b.is_ascii_whitespace())
                .filter(|w| !w.is_empty());
            match words.next() {
                Some(b"v") => c.positions += 1,
                Some(b"vt") => c.texcoords += 1,
                Some(b"vn") => c.normals += 1,
                Some(b"f") => {
                    let k = words.count() as u64;
                    c.faces += 1;
                    c.corners += k;
                    c.triangles += k.saturating_sub(2);
                }
                _ => {}
            }
        }
        c
    }

    /// The most vertices the parser can make: one per distinct (position, texcoord,
    /// normal) corner.
    pub fn max_vertices(&self) -> u64 {
        let combinations = self
            .positions
            .saturating_mul(self.texcoords.max(1))
            .saturating_mul(self.normals.max(1));
        combinations.min(self.corners)
    }
}

/// [`load_obj`] of bytes already read; `path` names them in messages and its folder is
/// where `.mtl` files are looked for.
pub fn parse_obj(bytes: Vec<u8>, path: &Path, budget: &mut ContentBudget) -> Result<ObjModel> {
    let bad = |reason: String| Error::Input {
        path: path.to_path_buf(),
        reason,
    };
    let counts = ObjCounts::of(&bytes);
    budget.charge(
        path,
        &format!("parsing its {} faces", counts.faces),
        counts.faces.saturating_mul(PARSE_BYTES_PER_FACE)
            + counts.corners.saturating_mul(PARSE_BYTES_PER_CORNER)
            + (counts.positions + counts.normals) * 12
            + counts.texcoords * 8,
    )?;
    budget.charge_each(
        path,
        "its vertices",
        counts.max_vertices(),
        BYTES_PER_VERTEX,
    )?;
    budget.charge_each(path, "its indices", counts.triangles * 3, BYTES_PER_INDEX)?;
    let options = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let folder = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    // The loader callback may only return tobj's errors: ours wait here.
    let refused: RefCell<Option<Error>> = RefCell::new(None);
    let defined_in: RefCell<HashMap<String, PathBuf>> = RefCell::new(HashMap::new());
    let (models, materials) = tobj::load_obj_buf(&mut Cursor::new(bytes), &options, |mtl| {
        let file = folder.join(mtl);
        let bytes = read_bounded(&file, MAX_MTL_BYTES, "MTL files")
            .map_err(|_| tobj::LoadError::OpenFileFailed)?;
        if let Err(e) = check_mtl_colours(&bytes, &file) {
            *refused.borrow_mut() = Some(e);
            return Err(tobj::LoadError::MaterialParseError);
        }
        let loaded = tobj::load_mtl_buf(&mut Cursor::new(bytes))?;
        let mut names = defined_in.borrow_mut();
        for m in &loaded.0 {
            names.entry(m.name.clone()).or_insert_with(|| file.clone());
        }
        Ok(loaded)
    })
    .map_err(|e| bad(format!("not a readable OBJ file: {e}")))?;
    if let Some(e) = refused.into_inner() {
        return Err(e);
    }
    // A missing or broken .mtl leaves the parts uncoloured rather than failing the model.
    let materials = materials.unwrap_or_else(|e| {
        log::warn!("{}: its materials are not used: {e}", path.display());
        Vec::new()
    });
    let defined_in = defined_in.into_inner();
    if models.iter().all(|m| m.mesh.indices.is_empty()) {
        return Err(bad("no faces".into()));
    }
    let mut parts = Vec::new();
    for m in models {
        let material = m.mesh.material_id.and_then(|k| materials.get(k));
        let mesh = part_mesh(m.mesh, &m.name, path)?;
        let diffuse = material.and_then(|mat| mat.diffuse).map(Vec3::from);
        let diffuse_texture = material
            .and_then(|mat| mat.diffuse_texture.as_ref())
            .map(|name| folder.join(name));
        let material = material.map(|mat| {
            let file = defined_in.get(&mat.name).cloned().unwrap_or_default();
            (mat.name.clone(), file)
        });
        parts.push(ObjPart {
            name: m.name,
            mesh,
            diffuse,
            diffuse_texture,
            material,
        });
    }
    Ok(ObjModel { parts })
}

/// One part's mesh from the parser's, checked.
fn part_mesh(t: tobj::Mesh, name: &str, path: &Path) -> Result<Mesh> {
    let bad = |reason: String| Error::Input {
        path: path.to_path_buf(),
        reason: format!("{name}: {reason}"),
    };
    let n = t.positions.len() / 3;
    let positions: Vec<Vec3> = t
        .positions
        .chunks_exact(3)
        .map(|p| Vec3::new(p[0], p[1], p[2]))
        .collect();
    if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
        return Err(bad(format!("vertex {} is not finite", i + 1)));
    }
    if let Some(&i) = t.indices.iter().find(|&&i| i as usize >= n) {
        return Err(bad(format!(
            "index {} is past the {n} vertices",
            i as u64 + 1
        )));
    }
    let texcoords = if t.texcoords.len() == 2 * n {
        t.texcoords
            .chunks_exact(2)
            .map(|c| Vec2::new(c[0], c[1]))
            .map(|c| if c.is_finite() { c } else { Vec2::ZERO })
            .collect()
    } else {
        vec![Vec2::ZERO; n]
    };
    let normals = if t.normals.len() == 3 * n {
        t.normals
            .chunks_exact(3)
            .map(|c| Vec3::new(c[0], c[1], c[2]).normalize_or(Vec3::Y))
            .collect()
    } else {
        generated_normals(&positions, &t.indices)
    };
    let mesh = Mesh {
        positions,
        normals,
        texcoords,
        tangents: Vec::new(),
        indices: t.indices,
    };
    mesh.validate()?;
    Ok(mesh)
}

/// Refuses a `Kd` (the diffuse reflectance the G-buffer uses) outside 0 ..= 1, by the
/// `.mtl` file's line — the same range as a glTF base colour.
fn check_mtl_colours(bytes: &[u8], file: &Path) -> Result<()> {
    let text = String::from_utf8_lossy(bytes);
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        if words.next() != Some("Kd") {
            continue;
        }
        for word in words {
            let v: f32 = word.parse().unwrap_or(f32::NAN);
            if !(0.0..=1.0).contains(&v) {
                return Err(Error::Input {
                    path: file.to_path_buf(),
                    reason: format!("line {}: Kd: {word} is out of range 0 ..= 1", i + 1),
                });
            }
        }
    }
    Ok(())
}

/// Area-weighted vertex normals of a triangle list (a vertex with no area around it
/// gets +Y rather than a NaN).
pub fn generated_normals(positions: &[Vec3], indices: &[u32]) -> Vec<Vec3> {
    let mut sum = vec![Vec3::ZERO; positions.len()];
    for t in indices.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| positions[i as usize]);
        // The cross product's length is twice the area: the weight comes with it.
        let n = (b - a).cross(c - a);
        for &i in t {
            sum[i as usize] += n;
        }
    }
    sum.into_iter().map(|n| n.normalize_or(Vec3::Y)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(name: &str, text: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("framework-obj-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn a_quad_is_triangulated_deduplicated_and_given_normals() {
        let p = write(
            "quad.obj",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
             f 1/1 2/2 3/3 4/4\n",
        );
        let m = load_obj(&p, &mut ContentBudget::unlimited()).unwrap();
        assert_eq!(m.triangles(), 2);
        let mesh = &m.parts[0].mesh;
        assert_eq!(mesh.positions.len(), 4);
        for n in &mesh.normals {
            assert!((*n - Vec3::Z).length() < 1e-6, "{n}");
        }
        assert_eq!(m.bounds(), (Vec3::ZERO, Vec3::new(1.0, 1.0, 0.0)));
    }

    #[test]
    fn the_mtl_gives_colour_and_texture() {
        write(
            "tex.mtl",
            "newmtl red\nKd 0.9 0.1 0.1\nmap_Kd checker.png\n",
        );
        let p = write(
            "tex.obj",
            "mtllib tex.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl red\nf 1/1 2/2 3/3\n",
        );
        let m = load_obj(&p, &mut ContentBudget::unlimited()).unwrap();
        assert_eq!(m.parts[0].diffuse, Some(Vec3::new(0.9, 0.1, 0.1)));
        assert_eq!(
            m.parts[0].diffuse_texture.as_deref(),
            Some(p.parent().unwrap().join("checker.png").as_path())
        );
    }

    #[test]
    fn bad_models_are_refused_by_name() {
        for (name, text, reason) in [
            (
                "range.obj",
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
                "not a readable OBJ",
            ),
            (
                "zero.obj",
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
                "not a readable OBJ",
            ),
            (
                "nan.obj",
                "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                "not finite",
            ),
            ("empty.obj", "v 0 0 0\n", "no faces"),
        ] {
            let p = write(name, text);
            let e = load_obj(&p, &mut ContentBudget::unlimited())
                .unwrap_err()
                .to_string();
            assert!(e.contains(name) && e.contains(reason), "{name}: {e}");
        }
        let p = write("big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        let e = load_obj(&p, &mut ContentBudget::new(100))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("big.obj: parsing its 1 faces needs an estimated"),
            "{e}"
        );
    }
}

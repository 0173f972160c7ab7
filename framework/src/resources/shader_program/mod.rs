//! Shader programs loaded from `shaders/Name.vs` + `shaders/Name.fs` (RenderChimp's
//! convention), with includes, a `#define` prefix, cached uniform locations, automatic
//! uniforms. How it draws (depth, blending, culling) is not the program's: that is a
//! [`super::Pipeline`]'s.

mod uniform_upload;

use super::preprocess::{preprocess, PreprocessedSource};
use super::source_dir::SourceDir;
use super::AutoUniform;
use super::{UniformValue, Uniforms, ATTRIBUTES};
use crate::{Error, Gl, Result};
use glow::HasContext;
use std::cell::RefCell;
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::rc::Rc;
pub(crate) use uniform_upload::TextureUnits;
use uniform_upload::{active_uniforms, UniformInfo};

/// The most views one layered draw renders (a cube map's six faces). Layered variants
/// see it as `MAX_VIEWS`.
pub const MAX_VIEWS: usize = 6;

/// The most options (`#pragma option NAME`) one program may declare.
pub const MAX_OPTIONS: usize = 8;

/// A value for each option of a program, in order (`None`: left a uniform).
type OptionValues = [Option<i32>; MAX_OPTIONS];

/// The vertex stage of every full-screen pass ([`ShaderProgram::load_fullscreen`]),
/// relative to the shader folder.
pub const FULLSCREEN_VS: &str = "framework/fullscreen.vs";

/// What the loader adds to the `#define` prefix of a program's layered variant. The
/// extension lets the vertex shader write `gl_Layer`; it must precede any code, so it
/// goes in the prefix rather than in an include.
const LAYERED_HEADER: &str =
    "#extension GL_ARB_shader_viewport_layer_array : require\n#define LAYERED 1\n";

/// A linked GL program. Freed on drop.
pub struct ShaderProgram {
    gl: Gl,
    raw: glow::Program,
    name: String,
    uniforms: HashMap<String, UniformInfo>,
    /// Automatic uniforms: which, where, and the array length (per-view arrays in a
    /// layered variant have one element per view).
    automatic: Vec<(AutoUniform, glow::NativeUniformLocation, usize)>,
    /// Shared with the layered variant, so values set on either apply to both.
    defaults: Rc<RefCell<Uniforms>>,
    warned: RefCell<HashSet<String>>,
    /// The files and prefix it was built from, to build the layered variant.
    source: (ShaderFile, ShaderFile, String),
    /// Whether this is a layered variant.
    is_layered: bool,
    /// The layered variant, built on first use.
    layered: RefCell<Option<Rc<ShaderProgram>>>,
    /// Whether its defaults are those of the program it was specialised from
    /// (`ShaderProgram::specialised`): a value (a default, or a node's) for a uniform the
    /// variant lacks — made a constant, or optimised away by its choices — is then
    /// skipped without a warning (the program it came from still warns of misspellings).
    inherits_defaults: bool,
    /// The specialised variants built so far, by their extra defines.
    specialised: RefCell<Vec<(String, Rc<ShaderProgram>)>>,
    /// Its options: the `int` uniforms its sources name in `#pragma option NAME` lines,
    /// which each draw makes constants ([`ShaderProgram::variant_for`]).
    options: Vec<String>,
    /// The variants built for the options' values so far.
    by_options: RefCell<Vec<(OptionValues, Rc<ShaderProgram>)>>,
    /// Every sampler uniform, and the unit it is parked on when a draw gives it no
    /// texture ([`TextureUnits`]).
    samplers: Vec<(glow::NativeUniformLocation, u32)>,
}

/// One shader file: a source and a path inside it.
#[derive(Clone, Debug)]
struct ShaderFile {
    dir: SourceDir,
    rel: PathBuf,
}

impl ShaderProgram {
    /// Loads `name.vs` and `name.fs` from `dir` (a folder or the embedded shaders).
    /// `defines` is inserted after `#version` (e.g. `"#define MODE 2\n"`).
    pub fn load(gl: &Gl, dir: &SourceDir, name: &str, defines: &str) -> Result<Self> {
        let file = |ext: &str| ShaderFile {
            dir: dir.clone(),
            rel: PathBuf::from(format!("{name}.{ext}")),
        };
        Self::build(gl, name, &file("vs"), &file("fs"), defines, false, &[])
    }

    /// A full-screen pass: `name.fs` from `dir` over the framework's full-screen
    /// triangle (`framework/fullscreen.vs` in `dir`: one triangle from `gl_VertexID`
    /// that covers the viewport, `Uv` 0..1 across it; one per view when layered).
    pub fn load_fullscreen(gl: &Gl, dir: &SourceDir, name: &str, defines: &str) -> Result<Self> {
        Self::load_over(gl, dir, FULLSCREEN_VS, name, defines)
    }

    /// `name.fs` from `dir` over the vertex stage `vertex` (a path in `dir`, e.g.
    /// `framework/screen_rect.vs`: a rectangle of pixels from `gl_VertexID`).
    pub fn load_over(
        gl: &Gl,
        dir: &SourceDir,
        vertex: &str,
        name: &str,
        defines: &str,
    ) -> Result<Self> {
        let file = |rel: String| ShaderFile {
            dir: dir.clone(),
            rel: PathBuf::from(rel),
        };
        let (vs, fs) = (file(vertex.into()), file(format!("{name}.fs")));
        Self::build(gl, name, &vs, &fs, defines, false, &[])
    }

    /// Like [`ShaderProgram::load`], for a program whose vertex outputs `varyings` are
    /// written, interleaved in that order, into a buffer by transform feedback
    /// (`Renderer::transform_vertices`); its fragment stage never runs.
    pub fn load_feedback(
        gl: &Gl,
        dir: &SourceDir,
        name: &str,
        defines: &str,
        varyings: &[&str],
    ) -> Result<Self> {
        let file = |ext: &str| ShaderFile {
            dir: dir.clone(),
            rel: PathBuf::from(format!("{name}.{ext}")),
        };
        Self::build(gl, name, &file("vs"), &file("fs"), defines, false, varyings)
    }

    /// Loads a program from two explicit files on disk.
    pub fn from_files(gl: &Gl, name: &str, vs: &Path, fs: &Path, defines: &str) -> Result<Self> {
        let file = |p: &Path| ShaderFile {
            dir: SourceDir::disk(p.parent().unwrap_or(Path::new("."))),
            rel: PathBuf::from(p.file_name().unwrap_or_default()),
        };
        Self::build(gl, name, &file(vs), &file(fs), defines, false, &[])
    }

    fn build(
        gl: &Gl,
        name: &str,
        vs_file: &ShaderFile,
        fs_file: &ShaderFile,
        defines: &str,
        is_layered: bool,
        varyings: &[&str],
    ) -> Result<Self> {
        let mut header = defines.to_string();
        if !header.is_empty() && !header.ends_with('\n') {
            header.push('\n');
        }
        header.push_str(crate::depth::shader_define(gl));
        if is_layered {
            if !header.is_empty() && !header.ends_with('\n') {
                header.push('\n');
            }
            header.push_str(LAYERED_HEADER);
            header.push_str(&format!("#define MAX_VIEWS {MAX_VIEWS}\n"));
        }
        let vs = preprocess(&vs_file.dir, &vs_file.rel, &header)?;
        let fs = preprocess(&fs_file.dir, &fs_file.rel, &header)?;
        let options = declared_options(&[&vs.text, &fs.text]);
        if options.len() > MAX_OPTIONS {
            return Err(Error::Invalid {
                what: format!("program '{name}'"),
                reason: format!(
                    "declares {} options (`#pragma option`), more than {MAX_OPTIONS}",
                    options.len()
                ),
            });
        }
        unsafe {
            let raw = gl.create_program().map_err(Error::Gl)?;
            let mut shaders = Vec::new();
            for (kind, src) in [(glow::VERTEX_SHADER, &vs), (glow::FRAGMENT_SHADER, &fs)] {
                match compile(gl, kind, src) {
                    Ok(s) => {
                        gl.attach_shader(raw, s);
                        shaders.push(s);
                    }
                    Err(e) => {
                        for s in shaders {
                            gl.delete_shader(s);
                        }
                        gl.delete_program(raw);
                        return Err(e);
                    }
                }
            }
            for (location, attribute) in ATTRIBUTES.iter().enumerate() {
                gl.bind_attrib_location(raw, location as u32, attribute);
            }
            if !varyings.is_empty() {
                gl.transform_feedback_varyings(raw, varyings, glow::INTERLEAVED_ATTRIBS);
            }
            gl.link_program(raw);
            for s in shaders {
                gl.detach_shader(raw, s);
                gl.delete_shader(s);
            }
            if !gl.get_program_link_status(raw) {
                let log = gl.get_program_info_log(raw);
                gl.delete_program(raw);
                return Err(Error::ShaderLink {
                    program: name.into(),
                    log: log.trim().into(),
                });
            }
            let (uniforms, samplers) = active_uniforms(gl, raw);
            let automatic = AutoUniform::ALL
                .iter()
                .filter_map(|a| {
                    uniforms
                        .get(a.name())
                        .map(|u| (*a, u.location, u.size.max(1) as usize))
                })
                .collect();
            Ok(ShaderProgram {
                gl: gl.clone(),
                raw,
                name: name.into(),
                uniforms,
                automatic,
                defaults: Rc::new(RefCell::new(Uniforms::new())),
                warned: RefCell::new(HashSet::new()),
                source: (vs_file.clone(), fs_file.clone(), defines.into()),
                is_layered,
                layered: RefCell::new(None),
                inherits_defaults: false,
                specialised: RefCell::new(Vec::new()),
                options,
                by_options: RefCell::new(Vec::new()),
                samplers,
            })
        }
    }

    /// The same shaders compiled with `LAYERED` defined: one instanced draw renders up to
    /// [`MAX_VIEWS`] views, instance `i` into layer `Layers[i]` of a layered target, and
    /// per-view uniforms are arrays (see `shaders/framework/common/views.glsl`). Built on first
    /// use and kept; it shares this program's default uniform values. Needs
    /// `GL_ARB_shader_viewport_layer_array` (`Capabilities::viewport_layer_array`).
    pub fn layered(&self) -> Result<Rc<ShaderProgram>> {
        if self.is_layered {
            return Err(Error::Invalid {
                what: format!("program '{}'", self.name),
                reason: "is already the layered variant".into(),
            });
        }
        if let Some(p) = self.layered.borrow().as_ref() {
            return Ok(p.clone());
        }
        let (vs, fs, defines) = &self.source;
        let mut variant = Self::build(
            &self.gl,
            &format!("{} (layered)", self.name),
            vs,
            fs,
            defines,
            true,
            &[],
        )?;
        variant.defaults = self.defaults.clone();
        variant.inherits_defaults = self.inherits_defaults;
        let variant = Rc::new(variant);
        *self.layered.borrow_mut() = Some(variant.clone());
        Ok(variant)
    }

    /// The same shaders with `defines` added to the prefix, for a shader that turns
    /// uniforms into constants under a define (`#ifdef X const bool B = false; #else
    /// uniform bool B; #endif`): a draw that always takes one path then pays for no
    /// other. Worth it where branches are not free — llvmpipe runs both sides of a
    /// branch on a uniform. Built on first use and kept, per `defines`; it shares this
    /// program's default uniform values (those of uniforms it lacks, such as the ones
    /// its defines made constants, it skips without a warning), and has a layered
    /// variant of its own.
    pub fn specialised(&self, defines: &str) -> Result<Rc<ShaderProgram>> {
        if self.is_layered {
            return Err(Error::Invalid {
                what: format!("program '{}'", self.name),
                reason: "is a layered variant: specialise the program it came from".into(),
            });
        }
        if let Some((_, p)) = self.specialised.borrow().iter().find(|(d, _)| d == defines) {
            return Ok(p.clone());
        }
        let (vs, fs, base) = &self.source;
        let mut all = base.clone();
        if !all.is_empty() && !all.ends_with('\n') {
            all.push('\n');
        }
        all.push_str(defines);
        let name = format!("{} ({})", self.name, defines.trim().replace('\n', ", "));
        let mut variant = Self::build(&self.gl, &name, vs, fs, &all, false, &[])?;
        variant.defaults = self.defaults.clone();
        variant.inherits_defaults = true;
        let variant = Rc::new(variant);
        self.specialised
            .borrow_mut()
            .push((defines.to_string(), variant.clone()));
        Ok(variant)
    }

    /// The variant a draw with these uniform values is shaded by: this program
    /// specialised ([`ShaderProgram::specialised`]) with each of its options
    /// (`#pragma option NAME` in its sources, for an `int` uniform the shader declares
    /// as `OPTION_NAME` when that is defined) a constant of the value the draw gives it
    /// — the first of `values` that has it, else this program's default, else 0, GL's
    /// value of a uniform never set. An option given a value that is not an `int` stays
    /// a uniform. `None` for a program without options, or one that is itself a variant.
    ///
    /// Why: a shader that picks its surface's features by uniforms (a pattern, a texture
    /// map or none) runs every feature for every pixel on llvmpipe, which executes both
    /// sides of a branch; its variants run only their own.
    pub fn variant_for(&self, values: &[&Uniforms]) -> Result<Option<Rc<ShaderProgram>>> {
        if self.options.is_empty() || self.inherits_defaults || self.is_layered {
            return Ok(None);
        }
        // Each option's constant (`None`: left a uniform), found without allocating:
        // this runs for every node drawn.
        let mut key: OptionValues = [None; MAX_OPTIONS];
        {
            let defaults = self.defaults.borrow();
            for (slot, name) in key.iter_mut().zip(&self.options) {
                let value = values
                    .iter()
                    .find_map(|u| u.get(name))
                    .or_else(|| defaults.get(name));
                *slot = match value {
                    Some(UniformValue::Int(v)) => Some(*v),
                    None => Some(0),
                    Some(_) => None,
                };
            }
        }
        if let Some((_, p)) = self.by_options.borrow().iter().find(|(k, _)| *k == key) {
            return Ok(Some(p.clone()));
        }
        let mut defines = String::new();
        for (name, value) in self.options.iter().zip(key) {
            if let Some(v) = value {
                defines.push_str(&format!("#define OPTION_{name} {v}\n"));
            }
        }
        let variant = self.specialised(&defines)?;
        self.by_options.borrow_mut().push((key, variant.clone()));
        Ok(Some(variant))
    }

    /// The program's options (`#pragma option NAME` lines of its sources).
    pub fn options(&self) -> &[String] {
        &self.options
    }

    /// The program's name (the file stem it was loaded from).
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The GL name.
    pub fn raw(&self) -> glow::Program {
        self.raw
    }

    /// Sets a program-level uniform value, uploaded on every draw with this program
    /// before the geometry's own values (which win).
    pub fn set_uniform(&self, name: &str, value: impl Into<UniformValue>) {
        self.defaults.borrow_mut().set(name, value);
    }

    /// The location of an active uniform (of an array: its first element).
    pub(crate) fn location(&self, name: &str) -> Option<glow::NativeUniformLocation> {
        self.uniforms.get(name).map(|u| u.location)
    }

    /// Whether the linked program has an active uniform of this name.
    pub fn has_uniform(&self, name: &str) -> bool {
        self.uniforms.contains_key(name)
    }

    pub(crate) fn automatic(&self) -> &[(AutoUniform, glow::NativeUniformLocation, usize)] {
        &self.automatic
    }
}

unsafe fn compile(gl: &glow::Context, kind: u32, src: &PreprocessedSource) -> Result<glow::Shader> {
    let shader = gl.create_shader(kind).map_err(Error::Gl)?;
    gl.shader_source(shader, &src.text);
    gl.compile_shader(shader);
    if gl.get_shader_compile_status(shader) {
        return Ok(shader);
    }
    let log = gl.get_shader_info_log(shader);
    gl.delete_shader(shader);
    let at = src.locate(&log);
    Err(Error::ShaderCompile {
        file: at.file,
        line: at.line,
        message: at.message,
        log: src.rewrite_log(&log),
    })
}

impl Drop for ShaderProgram {
    fn drop(&mut self) {
        unsafe { self.gl.delete_program(self.raw) }
    }
}

/// The names of `#pragma option NAME` lines in `sources`, each once, in order. GLSL
/// compilers ignore a pragma they do not know.
fn declared_options(sources: &[&str]) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for line in sources.iter().flat_map(|s| s.lines()) {
        let mut words = line.split_whitespace();
        if let (Some("#pragma"), Some("option"), Some(name), None) =
            (words.next(), words.next(), words.next(), words.next())
        {
            if !names.iter().any(|n| n == name) {
                names.push(name.to_string());
            }
        }
    }
    names
}

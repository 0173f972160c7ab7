//! The frame graph: a frame declared as passes that read and write typed resource
//! handles, culled to what the frame's output needs, then executed — and the report of
//! what ran is written by the execution itself, so it cannot disagree with it.
//!
//! Filament's FrameGraph is the model, reduced to what this program needs:
//!
//! ```text
//! let mut graph = FrameGraph::new();
//! let scene = graph.import::<Scene>("scene");
//! let gbuffer = graph.add_pass("gbuffer",
//!     |b| { b.read(scene); b.create::<GBuffer>("gbuffer") },   // setup: declare
//!     move |app| app.draw_gbuffer());                           // execute: draw
//! graph.add_pass("tonemap",
//!     |b| { b.read(gbuffer); let out = b.create::<Output>("image"); b.present(out) },
//!     move |app| app.tonemap());
//! graph.compile();              // walks back from the presented outputs
//! let report = graph.execute(&mut app)?;
//! ```
//!
//! * A handle names one *version* of a resource: writing a resource gives a new handle,
//!   so "composite writes hdr, bubbles read hdr and write it" is two versions, and a
//!   reader of the second depends on both passes. `Handle<GBuffer>` and `Handle<Hdr>`
//!   are different types: a pass cannot be handed the wrong kind.
//! * [`FrameGraph::compile`] keeps a pass when it writes a version that is needed — by a
//!   presented output or, transitively, by a kept pass — and it is not *up to date*
//!   (its output from an earlier frame is still valid: a cube map whose faces are not
//!   due). Everything else is culled, with the reason.
//! * Passes run in the order they were declared; there is no reordering and no memory
//!   aliasing. The GL objects behind the handles belong to their owners (the deferred
//!   renderer's per-size targets, the probes' cube maps): the graph decides *what runs*.
//!

use std::marker::PhantomData;

/// Resource kinds the framework's own passes use. Apps may declare their own: any type
/// can be a kind.
pub mod kinds {
    /// The scene as uploaded: what every view renders.
    pub struct Scene;
    /// A G-buffer (albedo + specular, normal + emissive, depth).
    pub struct GBuffer;
    /// Accumulated light.
    pub struct LightAccumulation;
    /// HDR colour.
    pub struct Hdr;
    /// A cube map of reflections.
    pub struct Reflection;
    /// The frame's tone-mapped output (the window or an image).
    pub struct Output;
}

/// One version of a resource of kind `T`.
pub struct Handle<T> {
    version: usize,
    _kind: PhantomData<fn() -> T>,
}

impl<T> Clone for Handle<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Handle<T> {}

impl<T> std::fmt::Debug for Handle<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Handle({})", self.version)
    }
}

/// Why a pass did not run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SkipReason {
    /// Nothing read what it writes.
    Unread,
    /// Its output from an earlier frame is still valid.
    UpToDate,
}

/// What a frame ran and what it skipped, written as it executed.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FrameReport {
    /// Names of the passes that ran, in order.
    pub ran: Vec<String>,
    /// Names of the passes culled, and why.
    pub skipped: Vec<(String, SkipReason)>,
}

impl FrameReport {
    /// How many passes were skipped for `reason`.
    pub fn skipped_for(&self, reason: SkipReason) -> usize {
        self.skipped.iter().filter(|(_, r)| *r == reason).count()
    }

    /// Whether a pass of this name ran.
    pub fn ran(&self, name: &str) -> bool {
        self.ran.iter().any(|n| n == name)
    }

    /// The skipped passes whose name starts with `prefix`, and why.
    pub fn skipped_starting(&self, prefix: &str) -> Vec<SkipReason> {
        self.skipped
            .iter()
            .filter(|(n, _)| n.starts_with(prefix))
            .map(|(_, r)| *r)
            .collect()
    }
}

struct Version {
    name: String,
}

type Execute<'a, C, E> = Box<dyn FnOnce(&mut C) -> Result<(), E> + 'a>;

struct PassNode<'a, C, E> {
    name: String,
    reads: Vec<usize>,
    writes: Vec<usize>,
    up_to_date: bool,
    execute: Option<Execute<'a, C, E>>,
    /// Set by [`FrameGraph::compile`].
    runs: bool,
}

/// Declares one pass's resources (inside [`FrameGraph::add_pass`]'s setup).
pub struct PassBuilder<'g> {
    versions: &'g mut Vec<Version>,
    presented: &'g mut Vec<usize>,
    reads: Vec<usize>,
    writes: Vec<usize>,
    up_to_date: bool,
}

impl PassBuilder<'_> {
    /// A new resource, written by this pass (its first version). Returns its handle.
    pub fn create<T>(&mut self, name: &str) -> Handle<T> {
        let h = new_version(self.versions, name);
        self.writes.push(h.version);
        h
    }

    /// This pass reads `h`: the pass that wrote it must run first.
    pub fn read<T>(&mut self, h: Handle<T>) -> Handle<T> {
        self.reads.push(h.version);
        h
    }

    /// This pass writes `h`'s resource: returns the handle of the new version. (A pass
    /// that blends over a resource reads it and writes it.)
    pub fn write<T>(&mut self, h: Handle<T>) -> Handle<T> {
        let name = self.versions[h.version].name.clone();
        let next = new_version(self.versions, &name);
        self.writes.push(next.version);
        next
    }

    /// `h` is a result of the frame: the passes that make it are kept.
    pub fn present<T>(&mut self, h: Handle<T>) -> Handle<T> {
        self.presented.push(h.version);
        h
    }

    /// This pass's output from an earlier frame is still valid: it will not run, and
    /// its readers read that output.
    pub fn up_to_date(&mut self) {
        self.up_to_date = true;
    }
}

fn new_version<T>(versions: &mut Vec<Version>, name: &str) -> Handle<T> {
    versions.push(Version { name: name.into() });
    Handle {
        version: versions.len() - 1,
        _kind: PhantomData,
    }
}

/// One frame's passes, run against a context `C` (whatever the passes need: the app,
/// or a renderer and a world) with errors `E`.
pub struct FrameGraph<'a, C, E> {
    versions: Vec<Version>,
    passes: Vec<PassNode<'a, C, E>>,
    presented: Vec<usize>,
    compiled: bool,
}

impl<'a, C, E> Default for FrameGraph<'a, C, E> {
    fn default() -> Self {
        FrameGraph {
            versions: Vec::new(),
            passes: Vec::new(),
            presented: Vec::new(),
            compiled: false,
        }
    }
}

/// A pass within its graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PassId(usize);

impl<'a, C, E> FrameGraph<'a, C, E> {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// A resource made outside the graph (the scene, a window): no pass writes its
    /// first version.
    pub fn import<T>(&mut self, name: &str) -> Handle<T> {
        new_version(&mut self.versions, name)
    }

    /// Declares a pass, in execution order: `setup` declares what it reads and writes
    /// and returns whatever the caller needs of it (usually the handles it wrote);
    /// `execute` runs it, if the graph keeps it.
    pub fn add_pass<D>(
        &mut self,
        name: impl Into<String>,
        setup: impl FnOnce(&mut PassBuilder) -> D,
        execute: impl FnOnce(&mut C) -> Result<(), E> + 'a,
    ) -> D {
        let mut builder = PassBuilder {
            versions: &mut self.versions,
            presented: &mut self.presented,
            reads: Vec::new(),
            writes: Vec::new(),
            up_to_date: false,
        };
        let data = setup(&mut builder);
        let (reads, writes, up_to_date) = (builder.reads, builder.writes, builder.up_to_date);
        self.passes.push(PassNode {
            name: name.into(),
            reads,
            writes,
            up_to_date,
            execute: Some(Box::new(execute)),
            runs: false,
        });
        self.compiled = false;
        data
    }

    /// The pass declared last.
    pub fn last_pass(&self) -> Option<PassId> {
        self.passes.len().checked_sub(1).map(PassId)
    }

    /// Culls: walking back from the last pass, a pass runs when it writes a needed
    /// version and is not up to date; what a running pass reads becomes needed.
    pub fn compile(&mut self) {
        let mut needed = vec![false; self.versions.len()];
        for &v in &self.presented {
            needed[v] = true;
        }
        for pass in self.passes.iter_mut().rev() {
            let wanted = pass.writes.iter().any(|&w| needed[w]);
            pass.runs = wanted && !pass.up_to_date;
            if pass.runs {
                for &r in &pass.reads {
                    needed[r] = true;
                }
            }
        }
        self.compiled = true;
    }

    /// Whether a pass will run (after [`FrameGraph::compile`]).
    pub fn runs(&self, pass: PassId) -> bool {
        assert!(self.compiled, "compile the graph before asking");
        self.passes[pass.0].runs
    }

    /// Runs the kept passes in order. The report lists a pass as run once its execute
    /// returned; the first error stops the frame.
    pub fn execute(self, context: &mut C) -> Result<FrameReport, E> {
        self.execute_observed(context, &mut NoObserver)
    }

    /// [`FrameGraph::execute`], telling `observer` when each kept pass starts and ends
    /// (to time it, say).
    pub fn execute_observed(
        mut self,
        context: &mut C,
        observer: &mut dyn PassObserver<C>,
    ) -> Result<FrameReport, E> {
        if !self.compiled {
            self.compile();
        }
        let mut report = FrameReport::default();
        for pass in &mut self.passes {
            if pass.runs {
                let execute = pass.execute.take().expect("each pass executes once");
                observer.before(context, &pass.name);
                execute(context)?;
                observer.after(context, &pass.name);
                report.ran.push(std::mem::take(&mut pass.name));
            } else {
                let why = if pass.up_to_date {
                    SkipReason::UpToDate
                } else {
                    SkipReason::Unread
                };
                report.skipped.push((std::mem::take(&mut pass.name), why));
            }
        }
        Ok(report)
    }
}

/// Told when each executed pass starts and ends.
pub trait PassObserver<C> {
    /// Before pass `name` runs.
    fn before(&mut self, context: &mut C, name: &str);
    /// After it returned successfully.
    fn after(&mut self, context: &mut C, name: &str);
}

struct NoObserver;

impl<C> PassObserver<C> for NoObserver {
    fn before(&mut self, _: &mut C, _: &str) {}
    fn after(&mut self, _: &mut C, _: &str) {}
}

#[cfg(test)]
#[path = "frame_graph_tests.rs"]
mod tests;

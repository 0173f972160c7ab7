//! The frame plan: "skip what a scene doesn't need" as data, not scattered `if`s.
//!
//! Each frame, passes are declared with the resources they read and write; then
//! [`FramePlan::cull`] keeps only the passes whose outputs are read — by the frame's
//! final output or, transitively, by another kept pass — and a pass can also be
//! declared already up to date (its result from an earlier frame is still valid).
//! After executing what the plan keeps, [`FramePlan::report`] says what ran and what
//! was skipped and why, for tests and the benchmark to count. (Filament's FrameGraph,
//! reduced to what this program needs: no resource aliasing, no reordering.)

/// Why a pass did not run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SkipReason {
    /// Nothing read what it writes.
    Unread,
    /// Its output from an earlier frame is still valid.
    UpToDate,
}

#[derive(Clone, Debug)]
struct Pass {
    name: String,
    reads: Vec<String>,
    writes: Vec<String>,
    up_to_date: bool,
    run: bool,
}

/// One frame's passes.
#[derive(Clone, Debug, Default)]
pub struct FramePlan {
    passes: Vec<Pass>,
    culled: bool,
}

/// A pass handle within its plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PassId(usize);

/// What ran and what was skipped.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct PlanReport {
    /// Names of the passes that ran, in order.
    pub ran: Vec<String>,
    /// Names of the skipped passes and why.
    pub skipped: Vec<(String, SkipReason)>,
}

impl PlanReport {
    /// How many passes were skipped for `reason`.
    pub fn skipped_for(&self, reason: SkipReason) -> usize {
        self.skipped.iter().filter(|(_, r)| *r == reason).count()
    }

    /// Whether a pass of this name ran.
    pub fn ran(&self, name: &str) -> bool {
        self.ran.iter().any(|n| n == name)
    }
}

impl FramePlan {
    /// An empty plan.
    pub fn new() -> Self {
        Self::default()
    }

    /// Declares a pass. Declare passes in execution order.
    pub fn pass(&mut self, name: &str, reads: &[&str], writes: &[&str]) -> PassId {
        self.passes.push(Pass {
            name: name.into(),
            reads: reads.iter().map(|s| s.to_string()).collect(),
            writes: writes.iter().map(|s| s.to_string()).collect(),
            up_to_date: false,
            run: false,
        });
        PassId(self.passes.len() - 1)
    }

    /// Marks a pass's output as still valid from an earlier frame: it will not run,
    /// and its readers read that output.
    pub fn mark_up_to_date(&mut self, id: PassId) {
        self.passes[id.0].up_to_date = true;
    }

    /// Keeps the passes needed to produce `outputs`: walking backwards, a pass runs if
    /// it writes a resource that is needed and it is not up to date; the resources a
    /// running pass reads become needed.
    pub fn cull(&mut self, outputs: &[&str]) {
        let mut needed: Vec<String> = outputs.iter().map(|s| s.to_string()).collect();
        for pass in self.passes.iter_mut().rev() {
            let wanted = pass.writes.iter().any(|w| needed.contains(w));
            pass.run = wanted && !pass.up_to_date;
            if pass.run {
                needed.extend(pass.reads.iter().cloned());
            }
        }
        self.culled = true;
    }

    /// Whether the pass runs this frame (after [`FramePlan::cull`]).
    pub fn runs(&self, id: PassId) -> bool {
        debug_assert!(self.culled, "cull the plan before asking");
        self.passes[id.0].run
    }

    /// What ran and what did not.
    pub fn report(&self) -> PlanReport {
        let mut r = PlanReport::default();
        for p in &self.passes {
            if p.run {
                r.ran.push(p.name.clone());
            } else {
                let why = if p.up_to_date {
                    SkipReason::UpToDate
                } else {
                    SkipReason::Unread
                };
                r.skipped.push((p.name.clone(), why));
            }
        }
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unread_passes_are_culled_transitively() {
        let mut p = FramePlan::new();
        let cap_a = p.pass("capture a", &["scene"], &["reflection a"]);
        let cap_b = p.pass("capture b", &["scene"], &["reflection b"]);
        let gbuf = p.pass("gbuffer", &["scene"], &["gbuffer"]);
        let lights = p.pass("lights", &["gbuffer"], &["light"]);
        let comp = p.pass("composite", &["gbuffer", "light"], &["hdr"]);
        let bubbles = p.pass("bubbles", &["hdr", "reflection a"], &["hdr"]);
        let debug = p.pass("debug view", &["gbuffer"], &["debug image"]);
        let tone = p.pass("tonemap", &["hdr"], &["output"]);
        p.cull(&["output"]);
        for id in [cap_a, gbuf, lights, comp, bubbles, tone] {
            assert!(p.runs(id));
        }
        assert!(!p.runs(cap_b), "nobody samples reflection b");
        assert!(!p.runs(debug), "nobody reads the debug image");
        let r = p.report();
        assert_eq!(r.skipped_for(SkipReason::Unread), 2);
        assert!(r.ran("tonemap") && !r.ran("capture b"));
    }

    #[test]
    fn up_to_date_passes_do_not_run_and_do_not_pull_their_inputs() {
        let mut p = FramePlan::new();
        let scene = p.pass("scene upload", &[], &["scene"]);
        let cap = p.pass("capture", &["scene"], &["reflection"]);
        let draw = p.pass("bubbles", &["reflection"], &["output"]);
        p.mark_up_to_date(cap);
        p.cull(&["output"]);
        assert!(p.runs(draw) && !p.runs(cap) && !p.runs(scene));
        assert_eq!(p.report().skipped_for(SkipReason::UpToDate), 1);
    }
}

//! Keeping the bubbles' reflections up to date at a fraction of the report's cost.
//!
//! The report's scheme is six faces of every bubble's cube map, every frame; its
//! section 4 proposes updating every n-th frame, updating only a few per frame, and
//! sharing one map between bubbles close together. Each is a setting here
//! ([`settings`]), with an adaptive policy that spends a per-frame capture budget where
//! it cuts the most error over the bubbles' pixels ([`schedule`], [`capture_cost`]);
//! in the window, that budget is also held to a frame-time target ([`frame_pacing`]).
//!
//! A *probe* ([`probe`]) is one cube map and the bubbles that sample it. Each face
//! remembers when it was last captured and what it saw ([`invalidation`]); a stale
//! face can be corrected for the lamps' change since ([`lamp_history`]).

pub mod capture_cost;
pub mod capture_timing;
pub(crate) mod captures;
mod face_meshes;
pub mod frame_pacing;
pub mod invalidation;
pub mod lamp_history;
mod maps;
pub(crate) mod planning;
pub mod probe;
pub mod schedule;
pub mod settings;
pub mod state;

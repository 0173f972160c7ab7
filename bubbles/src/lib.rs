//! Soap bubbles after the 2014 EDAN35 project: translucency, simplex-noise wobble and
//! colour, a physically built thin-film gradient, and a dynamic cube map per bubble.
//!
//! The folders are the architecture, and the module paths are the folders:
//!
//! * [`physics`] — what needs no GL: the spectrum and thin-film optics, the gradient
//!   built from them, the simplex noise's CPU reference;
//! * [`render`] — one frame: the app ([`render::app::BubblesApp`]), back-to-front
//!   ordering, the bubble's look and render modes, the GPU memory estimate;
//! * [`reflections`] — keeping every bubble's cube map up to date: the settings and
//!   presets, the schedule, the probes, invalidation, the cost model, the lamp history;
//! * [`cli`] — the program around it: scene files, the settings resolver, the
//!   window demo, the embedded assets;
//! * [`bench`] — the benchmark and its plot.
#![warn(missing_docs)]

pub mod bench;
pub mod cli;
mod error;
pub mod physics;
pub mod reflections;
pub mod render;

pub use error::Error;

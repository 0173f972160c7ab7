//! Soap bubbles after the 2014 EDAN35 project: translucency, simplex-noise wobble and
//! colour, a physically built thin-film gradient, and a dynamic cube map per bubble.
//!
//! The folders are the architecture:
//!
//! * [`physics`] — what needs no GL: the spectrum and thin-film optics, the gradient
//!   built from them, the simplex noise's CPU reference;
//! * [`render`] — one frame: the app ([`app::BubblesApp`]), reflection probes and
//!   their policy, back-to-front ordering, the bubble's look and render modes, the GPU
//!   memory estimate;
//! * [`cli`] — the program around it: scene files, the settings resolver, the
//!   window demo, the embedded assets;
//! * [`bench`] — the benchmark and its plot.
//!
//! Each module is also re-exported at the top (`bubbles::noise`, `bubbles::app`, …).
#![warn(missing_docs)]

pub mod bench;
mod error;

/// What needs no GL: optics, the gradient, the noise's CPU reference.
pub mod physics {
    pub mod film_table;
    pub mod gradient;
    pub mod noise;
    pub mod spectrum;
    pub mod thin_film;
}

/// One frame of bubbles and everything it decides.
pub mod render {
    pub mod app;
    pub mod bubble;
    pub mod capture_cost;
    pub mod film;
    pub mod invalidation;
    pub mod look;
    pub mod memory;
    pub mod mode;
    pub mod ordering;
    pub mod pass_timer;
    pub mod probe;
    pub mod reflections;
    pub mod schedule;
    pub mod tessellation;
}

/// The program around the renderer: scene files, settings, the window demo, assets.
pub mod cli {
    pub mod assets;
    pub mod demo;
    pub mod scene;
    pub mod settings;
}

pub use bench::plot;
pub use cli::{assets, demo, scene, settings};
pub use error::Error;
pub use physics::{film_table, gradient, noise, spectrum, thin_film};
pub use render::{
    app, bubble, capture_cost, film, invalidation, look, memory, mode, ordering, pass_timer, probe,
    reflections, schedule, tessellation,
};

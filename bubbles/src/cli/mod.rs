//! The program around the renderer: scene files, settings, the window demo, assets.

pub mod assets;
pub mod demo;
pub mod scene;
pub mod settings;

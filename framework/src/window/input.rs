//! Keyboard and mouse state gathered between two frames.

use crate::fly_camera::FlyInput;
use crate::orbit_camera::OrbitInput;
use glam::{Vec2, Vec3};
use std::collections::HashSet;
pub use winit::keyboard::KeyCode;

/// What the user did since the previous frame, and what is held now.
#[derive(Clone, Debug, Default)]
pub struct Input {
    /// Keys held down now.
    pub held: HashSet<KeyCode>,
    /// Keys pressed since the last frame (not repeats).
    pub pressed: Vec<KeyCode>,
    /// Cursor movement in pixels while the left or right mouse button is held.
    pub drag: Vec2,
    /// Cursor movement in pixels while the middle button is held.
    pub middle_drag: Vec2,
    /// Wheel steps since the last frame, away from the user positive (a touchpad's
    /// pixels count 40 to a step).
    pub scroll: f32,
    /// Whether the left or right button is held.
    pub button_held: bool,
    /// Whether the middle button is held.
    pub middle_held: bool,
    /// Files dropped onto the window since the last frame.
    pub dropped: Vec<std::path::PathBuf>,
}

impl Input {
    /// Whether `key` went down since the last frame.
    pub fn was_pressed(&self, key: KeyCode) -> bool {
        self.pressed.contains(&key)
    }

    /// WASD + Q/E + Shift and the mouse drag, as the fly camera reads them.
    pub fn fly(&self) -> FlyInput {
        let axis = |plus: KeyCode, minus: KeyCode| {
            self.held.contains(&plus) as i32 as f32 - self.held.contains(&minus) as i32 as f32
        };
        FlyInput {
            movement: Vec3::new(
                axis(KeyCode::KeyD, KeyCode::KeyA),
                axis(KeyCode::KeyE, KeyCode::KeyQ),
                axis(KeyCode::KeyS, KeyCode::KeyW),
            ),
            look: self.drag,
            fast: self.held.contains(&KeyCode::ShiftLeft)
                || self.held.contains(&KeyCode::ShiftRight),
        }
    }

    /// The drags and the wheel, as the orbit camera reads them.
    pub fn orbit(&self) -> OrbitInput {
        OrbitInput {
            rotate: self.drag,
            pan: self.middle_drag,
            dolly: self.scroll,
        }
    }

    pub(crate) fn end_frame(&mut self) {
        self.pressed.clear();
        self.drag = Vec2::ZERO;
        self.middle_drag = Vec2::ZERO;
        self.scroll = 0.0;
        self.dropped.clear();
    }
}

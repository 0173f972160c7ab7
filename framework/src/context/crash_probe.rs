//! Mesa's override variables can make context creation crash instead of fail.
//!
//! `MESA_EXTENSION_OVERRIDE=-GL_ARB_texture_float` (or any other extension GL 3.3 core is
//! built from) and `MESA_GLSL_VERSION_OVERRIDE=110` end in SIGSEGV inside
//! `OSMesaCreateContextAttribs` or `eglCreateContext` on Mesa 22.3, before any GL call
//! could tell what is missing: there is nothing to check beforehand. So when one of
//! these variables is set, the context is first made in a forked child; a child that
//! dies by a signal turns into an error that names the variables, and the parent never
//! calls into the driver with them. Without the variables nothing is forked.

use std::time::{Duration, Instant};

/// The variables that change what Mesa builds a context from.
pub(crate) const OVERRIDES: [&str; 3] = [
    "MESA_EXTENSION_OVERRIDE",
    "MESA_GL_VERSION_OVERRIDE",
    "MESA_GLSL_VERSION_OVERRIDE",
];

/// How long the child may take before it is taken as hung (and killed).
const PATIENCE: Duration = Duration::from_secs(30);

/// The override variables set, as `NAME=value`, if any.
fn overrides_set() -> Vec<String> {
    OVERRIDES
        .iter()
        .filter_map(|name| {
            let value = std::env::var(name).ok().filter(|v| !v.is_empty())?;
            Some(format!("{name}={}", crate::input_file::excerpt(&value)))
        })
        .collect()
}

/// `Err(reason)` when making a context with `start` crashes the process; `Ok` when it
/// does not or when no override variable is set (then `start` is not run here).
pub(crate) fn survives(start: fn() -> bool) -> Result<(), String> {
    let set = overrides_set();
    if set.is_empty() {
        return Ok(());
    }
    // SAFETY: the child only makes a context and leaves with `_exit`, running no
    // destructor and touching no state the parent shares.
    let pid = unsafe { libc::fork() };
    if pid < 0 {
        return Ok(()); // No probe possible: go on as without one.
    }
    if pid == 0 {
        let code = if start() { 0 } else { 1 };
        unsafe { libc::_exit(code) }
    }
    let started = Instant::now();
    let mut status = 0;
    loop {
        let done = unsafe { libc::waitpid(pid, &mut status, libc::WNOHANG) };
        if done == pid {
            break;
        }
        if done < 0 || started.elapsed() > PATIENCE {
            unsafe {
                libc::kill(pid, libc::SIGKILL);
                libc::waitpid(pid, &mut status, 0);
            }
            return Ok(());
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    if libc::WIFSIGNALED(status) {
        return Err(format!(
            "the driver crashed (signal {}) making a GL 3.3 core context with {} set: the \
             override removes something that GL 3.3 core or its shading language is built \
             from; unset it, or remove only optional extensions",
            libc::WTERMSIG(status),
            set.join(" ")
        ));
    }
    Ok(())
}

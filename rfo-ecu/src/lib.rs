//! The C API of the observer core for ECU integrators (`include/rfo.h`): the caller owns the
//! storage of each observer (an `rfo_observer`, static RAM on an ECU), fills an `rfo_params`
//! (nominal values from `rfo_params_nominal`), and calls `rfo_step` once per sample period T_s.
//! No allocation, no std; every function refuses null pointers and a storage that was never
//! initialised. The only module with `unsafe` is [`capi`].

#![cfg_attr(not(test), no_std)]

#[cfg(test)]
extern crate std;

pub mod capi;

/// What the bare-metal build does on a panic, which the core does not mean to reach: stop
/// (a watchdog resets an ECU). The host's builds (tests, the rlib) have std's.
#[cfg(all(not(test), target_os = "none"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {
        core::hint::spin_loop();
    }
}

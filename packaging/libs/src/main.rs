//! `fmu-libs`: builds every shipped FMU's library for the platforms this machine can build into
//! the cache (`make fmus` runs it beside the packaging tool's compile; packaging then finds them
//! there).

use std::process::ExitCode;

fn main() -> ExitCode {
    let platforms = fmu_libs::platforms_to_build();
    for lib in &fmu_libs::LIBRARIES {
        if let Err(e) = fmu_libs::build(lib, &platforms, false) {
            eprintln!("fmu-libs: {e}");
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}

#pragma once
// The entry functions of the fuzz targets, shared by the libFuzzer binaries (fuzz_script,
// fuzz_restart, fuzz_mesh) and the regression replay test (fuzz_replay), which is built by every
// compiler. Each takes arbitrary bytes and returns normally for any input servodem handles:
// a servodem::Error is the expected answer to bad input. Anything else (another exception, a
// crash, a sanitizer report, a hang) is a finding; an unexpected exception calls abort().
//
// Both run inside a sandbox folder: a fresh temporary folder that becomes the working
// directory, emptied before every input and refilled with a few small scene files (bed.data,
// plate.stl, paddle.stl, settings.inc). Scripts may not name absolute paths, '~' or '..', so
// every file they read or write is inside it; every `run` does at most a few steps, and a
// script executes a bounded number of commands (label/jump loops end).

#include <cstddef>
#include <cstdint>
#include <string>

namespace servodem::fuzz {

/// Steps each `run` command does at most.
inline constexpr long long max_steps_per_run = 5;
/// Commands one input may execute (including those of loops, `if` and `run every`).
inline constexpr long long max_commands = 3000;

/// The bytes as a script file named in.fuzz.
void run_script(const std::uint8_t* data, std::size_t size);

/// The bytes as a restart file: parsed as they are, then with every checksum repaired (so
/// mutations reach the section readers), restored into a bare simulation, described as
/// `servodem restart-info` does, and read by a script (`read_restart`, the servo_plate fixes
/// redefined, two steps). Bytes in LIGGGHTS 3.8's layout (no checksums) go to that reader as
/// they are, then through the same script (seed: corpus/restart/liggghts-2proc.rst, written
/// from tests/unit/io/liggghts_image.h).
void run_restart(const std::uint8_t* data, std::size_t size);

/// The bytes as a mesh file: read as STL (ASCII or binary), OBJ and legacy VTK, and every
/// soup that reads built into a TriMesh with and without healing. Needs no sandbox.
void run_mesh(const std::uint8_t* data, std::size_t size);

/// Writes the restart seed corpus (servo-5.rst, servo-10.rst, bare.rst) into `folder`, made
/// by the sandbox's scenes (`fuzz_replay make-restart-seeds FOLDER`).
void write_restart_seeds(const std::string& folder);

}  // namespace servodem::fuzz

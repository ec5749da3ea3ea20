#pragma once
// User printf formats for one number (`thermo_modify format`, `dump_modify format`): checked
// when the script gives them, so printing can never read an argument that is not there.

#include <string>

namespace servodem::io {

/// What a format must convert.
enum class NumberKind { integer, floating, any };

/// Checks that `format` holds exactly one printf conversion (`%%` aside) of the given kind:
/// integer d i u o x X, floating e f g a (either case). Returns "" or the error text, which
/// names `what` ("thermo", "dump").
std::string check_printf_number(const std::string& format, NumberKind kind,
                                const std::string& what);

/// Prints `v` with a checked format: an integer conversion gets a 64-bit integer (the length
/// widened to ll, as LIGGGHTS widens %d to its bigint format), a floating one the double.
std::string printf_number(const std::string& format, double v);

}  // namespace servodem::io

#pragma once
// A word of a script line: its text after quote removal and substitution, and exactly where it
// came from, so every error can point at it.

#include <string>

#include "util/source.h"

namespace servodem::script {

struct Word {
  std::string text;     ///< quotes removed, `$` references substituted
  SourceSpan span;      ///< the word in its physical line (quotes included); for a substituted
                        ///< word, the `$` reference, with `span.origin` set
  bool quoted = false;  ///< written in "…", '…' or """…""" (so never a keyword or number to
                        ///< the lexer; commands may still read it as one)
};

}  // namespace servodem::script

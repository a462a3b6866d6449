// Who reads a message about a run folder or a policy argument: someone at the command line, who
// typed options (--out, --resume, --suckers), or someone in Python, who passed arguments
// (out=, resume=True, suckers=). Both are told the same facts, each in the words they can act
// on; the command line's wording is the default of every function that takes an Audience.
#pragma once

#include <string>

namespace crawlerlab {

enum class Audience { cli, python };

// A path as `a` reads it in a message: as typed for the command line, quoted for Python.
inline std::string shown_path(Audience a, const std::string& path) {
  return a == Audience::python ? "'" + path + "'" : path;
}

// The command that continues the checkpointed run in `dir`.
inline std::string resume_command(Audience a, const std::string& dir) {
  return a == Audience::python ? "crawlerlab.train(..., out=" + shown_path(a, dir) + ", resume=True)"
                               : "crawlerlab train --resume " + dir;
}

}  // namespace crawlerlab

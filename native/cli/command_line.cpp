#include "command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "spheremesh/errors.h"

CommandLine::CommandLine(int argc, char** argv, const std::set<std::string>& valued,
                         const std::set<std::string>& flags) {
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool is_option = arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])) && arg[1] != '.';
    if (!is_option) {
      positional_.push_back(arg);
    } else if (valued.count(arg)) {
      if (i + 1 >= argc) throw UsageError(arg + " needs a value");
      values_[arg] = argv[++i];
    } else if (flags.count(arg)) {
      flags_.insert(arg);
    } else {
      throw UsageError("unknown option " + arg);
    }
  }
}

std::string CommandLine::text(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

double CommandLine::number(const std::string& name, double fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || errno != 0 || !std::isfinite(value)) {
    throw UsageError(name + " needs a number, got '" + it->second + "'");
  }
  return value;
}

int CommandLine::integer(const std::string& name, int fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(it->second.c_str(), &end, 10);
  if (end == it->second.c_str() || *end != '\0' || errno != 0 || value < -2147483647L ||
      value > 2147483647L) {
    throw UsageError(name + " needs a whole number, got '" + it->second + "'");
  }
  return static_cast<int>(value);
}

void CommandLine::require_positional(size_t count, const std::string& names) const {
  if (positional_.size() != count) {
    throw UsageError("expected " + names + " (got " + std::to_string(positional_.size()) + " arguments)");
  }
}

void write_text_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text;
    std::cout.flush();
    return;
  }
  std::ofstream file(path);
  if (!file || !(file << text)) throw spheremesh::InputError(path + ": cannot write the file");
}

#pragma once
// A small parser shared by the subcommands: positional arguments, `--name value` options and
// `--flag` switches, with one-line errors.
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CommandLine {
 public:
  /// `valued` options take the next argument as their value; `flags` take none. Anything else
  /// starting with "--" (or "-" followed by a letter, except "-o") is a usage error.
  CommandLine(int argc, char** argv, const std::set<std::string>& valued,
              const std::set<std::string>& flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) || flags_.count(name); }
  std::string text(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback) const;
  /// Throws UsageError unless there are exactly `count` positional arguments named `names`.
  void require_positional(size_t count, const std::string& names) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

/// Runs a subcommand's body, turning its exceptions into the CLI's one-line messages:
/// usage errors exit 2 (with the command's usage), input and other errors exit 1.
template <typename Body>
int run_reporting_errors(const char* usage, Body&& body) {
  try {
    return body();
  } catch (const UsageError& error) {
    std::cerr << "spheremesh: " << error.what() << "\nusage: " << usage << '\n';
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "spheremesh: " << error.what() << '\n';
    return 1;
  }
}

/// Writes `text` to `path`, or to stdout for "-" or an empty path; throws InputError naming the
/// target on any failure (a full disk included). A regular file is written beside the target and
/// renamed over it when complete, so it is never left half-written.
void write_text_output(const std::string& path, const std::string& text);

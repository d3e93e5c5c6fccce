#pragma once
// What a rejected call says: tests check the message names the problem, not only that it threw.
#include <string>

#include "spheremesh/errors.h"

namespace spheremesh::test {

/// The message of the InputError `call` throws, or "" when it throws none.
template <typename Call>
std::string input_error_message(Call&& call) {
  try {
    call();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace spheremesh::test

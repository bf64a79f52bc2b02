// Errors as values: every fallible function in core and io returns a Status or a Result<T>.
// Only src/cli turns them into a message on stderr and an exit code.
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace rotkey {

// The exit codes of the command line (docs/cli.md), so a Status maps to one directly.
enum class Code {
  kOk = 0,
  kUsage = 1,         // unknown option, missing or malformed argument
  kInvalidInput = 2,  // input unreadable or invalid
  kUnmet = 3,         // the work could not meet what was asked (e.g. --max-error exceeded)
  kOutputFailed = 4,  // output could not be written
};

// A failure with the place it happened: `where` is a JSON pointer (/tracks/3/values/7),
// a glTF path (animations[1].samplers[4].output) or a line (line 12); it may be empty.
struct Status {
  Code code = Code::kOk;
  std::string where;
  std::string message;

  bool ok() const { return code == Code::kOk; }
  static Status success() { return {}; }
};

inline Status invalidInput(std::string where, std::string message) {
  return {Code::kInvalidInput, std::move(where), std::move(message)};
}

// A value or the Status explaining why there is none.
template <typename T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}  // NOLINT: implicit on purpose, like std::optional
  Result(Status status) : state_(std::move(status)) {}  // NOLINT

  bool ok() const { return std::holds_alternative<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T& value() & { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  const Status& status() const { return std::get<Status>(state_); }

 private:
  std::variant<T, Status> state_;
};

// Non-fatal findings (a frame count that disagrees, a gimbal lock met), reported beside the data.
using Warnings = std::vector<std::string>;

}  // namespace rotkey

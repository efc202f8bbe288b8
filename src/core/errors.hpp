#pragma once
/** Typed errors and the process exit codes they map to (only src/cli catches them). */
#include <cstddef>
#include <stdexcept>
#include <string>

namespace optiline::core {

/** Process exit codes: distinct per failure class so scripts can tell them apart. */
enum class ExitCode : int {
  kOk = 0,
  kNegative = 1,     ///< the command ran and answered "no" (e.g. `diff` over tolerance)
  kInputError = 2,   ///< bad input file, bad CLI value, unreadable file
  kDeviceError = 3,  ///< OpenCL / GL failure where the user demanded that device
  kOutputError = 4,  ///< rendering or writing output failed
  kInternal = 5,     ///< a bug: an unexpected exception
};

/** Bad user input. `where` is "file:line" or "file#/json/pointer"; `what` says what was expected.
 */
class InputError : public std::runtime_error {
 public:
  InputError(std::string where, const std::string& message)
      : std::runtime_error(where.empty() ? message : where + ": " + message),
        where_(std::move(where)) {}
  /** The location part ("file:line", "file#/pointer"), possibly empty. */
  const std::string& where() const noexcept { return where_; }

 private:
  std::string where_;
};

/** A bad engine option: an InputError located at what the option means ("flight number",
 *  "mesh columns"), since an engine does not know the command line; src/cli maps option() to
 *  its flag. `Option` is the engine's enum of options; option_meaning(Option), found by
 *  argument-dependent lookup in the engine's namespace, says what each one means. */
template <typename Option>
class OptionError : public InputError {
 public:
  OptionError(Option option, const std::string& message)
      : InputError(std::string(option_meaning(option)), message),
        option_(option),
        message_(message) {}
  /** Which option. */
  Option option() const noexcept { return option_; }
  /** The reason, without the location. */
  const std::string& message() const noexcept { return message_; }

 private:
  Option option_;
  std::string message_;
};

/** An accelerator or GL failure: the message holds the API call text and status. */
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** Rendering or output-writing failure (Cairo status, file system). */
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** "path:line" for diagnostics. */
std::string where(const std::string& path, std::size_t line);

/** "path#/json/pointer" for diagnostics about a JSON field. */
std::string where_json(const std::string& path, const std::string& pointer);

}  // namespace optiline::core

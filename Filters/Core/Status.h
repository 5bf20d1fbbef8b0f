// Status: the one error convention of the core algorithms.
//
// Core functions never throw and never print; they return a Status whose message names the
// offending element (which feature, which vertex, which triangle). The VTK adapters turn a failed
// Status into vtkErrorMacro and an empty output.
#ifndef tqm_Status_h
#define tqm_Status_h

#include <string>
#include <utility>

namespace tqm
{

class Status
{
public:
  /// A successful status.
  Status() = default;

  /// A failed status with a message for the user.
  static Status Error(std::string message) { return Status(std::move(message)); }

  bool ok() const { return !this->Failed; }
  explicit operator bool() const { return this->ok(); }
  const std::string& message() const { return this->Message; }

private:
  explicit Status(std::string message)
    : Failed(true)
    , Message(std::move(message))
  {
  }

  bool Failed = false;
  std::string Message;
};

} // namespace tqm

#endif

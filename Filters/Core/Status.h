// Results and progress reporting shared by every algorithm of Filters/Core.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace mesh2fab
{

// Outcome of an algorithm: ok, or an error with a message for the user.
// Warnings do not stop an algorithm; they are collected for the caller to show.
class Status
{
public:
  static Status success() { return Status(); }
  static Status error(std::string message) { return Status(std::move(message), false); }
  static Status aborted() { return Status("aborted by the user", false, true); }

  bool ok() const { return this->Ok; }
  bool wasAborted() const { return this->Aborted; }
  const std::string& message() const { return this->Message; }
  explicit operator bool() const { return this->Ok; }

private:
  Status() = default;
  Status(std::string message, bool ok, bool aborted = false)
    : Ok(ok)
    , Aborted(aborted)
    , Message(std::move(message))
  {
  }
  bool Ok = true;
  bool Aborted = false;
  std::string Message;
};

// Called with a fraction in [0, 1]; returns false to ask the algorithm to stop.
using ProgressCallback = std::function<bool(double)>;

// Maps the progress of one step into a sub-range of the caller's progress.
class ProgressRange
{
public:
  ProgressRange(const ProgressCallback& callback, double begin = 0.0, double end = 1.0)
    : Callback(callback)
    , Begin(begin)
    , End(end)
  {
  }
  // Reports fraction f of this range; returns false when the user aborted.
  bool report(double f) const
  {
    return !this->Callback || this->Callback(this->Begin + (this->End - this->Begin) * f);
  }
  // The sub-range [a, b] (fractions of this range).
  ProgressRange sub(double a, double b) const
  {
    return ProgressRange(this->Callback,
      this->Begin + (this->End - this->Begin) * a,
      this->Begin + (this->End - this->Begin) * b);
  }

private:
  ProgressCallback Callback;
  double Begin;
  double End;
};

// Messages that do not stop an algorithm but that the user should see.
using Warnings = std::vector<std::string>;

} // namespace mesh2fab

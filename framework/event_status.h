#pragma once

#include <string>
#include <utility>

namespace hpomdp {

/// What an event handler or a monitor reports back to the Simulator.
class EventStatus {
 public:
  enum Severity { kDidNothing = 0, kSucceeded = 1, kReachedTermination = 2, kFailed = 3 };

  static EventStatus DidNothing() { return EventStatus(kDidNothing, ""); }
  static EventStatus Succeeded() { return EventStatus(kSucceeded, ""); }
  /// Ends the simulation cleanly (AdvanceTo returns early).
  static EventStatus ReachedTermination(std::string message) {
    return EventStatus(kReachedTermination, std::move(message));
  }
  /// Ends the simulation with an error (AdvanceTo throws std::runtime_error).
  static EventStatus Failed(std::string message) {
    return EventStatus(kFailed, std::move(message));
  }

  Severity severity() const { return severity_; }
  const std::string& message() const { return message_; }
  bool reached_termination() const { return severity_ == kReachedTermination; }
  bool failed() const { return severity_ == kFailed; }

 private:
  EventStatus(Severity severity, std::string message)
      : severity_(severity), message_(std::move(message)) {}

  Severity severity_;
  std::string message_;
};

}  // namespace hpomdp

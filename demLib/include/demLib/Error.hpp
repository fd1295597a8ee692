// Exceptions thrown by demLib. Messages name what is wrong and what is valid;
// callers (the solver) add the file name and stop cleanly.
#pragma once

#include <stdexcept>
#include <string>

namespace dem
{

/// A parameter is missing, unknown or out of range. keyword() names it
/// (e.g. "materials.glass.youngModulus").
class ParameterError : public std::runtime_error
{
public:
    ParameterError(std::string keyword, const std::string& message)
        : std::runtime_error(keyword + ": " + message), keyword_(std::move(keyword)), message_(message)
    {
    }

    const std::string& keyword() const { return keyword_; }
    /// What is wrong, without the keyword.
    const std::string& message() const { return message_; }

private:
    std::string keyword_;
    std::string message_;
};

/// The simulation cannot go on (NaN, a particle out of the domain, an
/// overlap far beyond a sane fraction of the radius). The state at the
/// moment of failure is still in the System and can be written.
class SimulationError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// Reading or writing a file failed (checkpoint, particle file).
class IoError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// A checkpoint file is damaged: truncated, of the wrong length, or its
/// checksum does not match (a write cut short by a kill or a full disk, a
/// bad copy). The message names the file and what is wrong. A checkpoint
/// that is intact but does not fit the case is an IoError, not this.
class CheckpointDamaged : public IoError
{
public:
    using IoError::IoError;
};

} // namespace dem

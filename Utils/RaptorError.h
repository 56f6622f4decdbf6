#ifndef RAPTOR_RAPTOR_ERROR_H
#define RAPTOR_RAPTOR_ERROR_H

#include <stdexcept>
#include <string>

namespace RAPTOR {

/// The one exception type the library throws for bad input: a missing or malformed
/// robot description, a wrong vector size, an unknown frame, NaN in a decision vector.
/// The message always says what was wrong and where (file, class, index, sizes).
class RaptorError : public std::runtime_error {
  public:
    explicit RaptorError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace RAPTOR

#endif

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

/// A RaptorError about one entry of a decision vector z: "<where>: z(<index>) <what>". It keeps
/// the parts, so that a composite (TrajectoryGroup) can restate it in its own caller's terms:
/// the index in the composite's z, and the composite's name in front.
class DecisionVectorError : public RaptorError {
  public:
    DecisionVectorError(const std::string& where_in, long index_in, const std::string& what_in)
        : RaptorError(where_in + ": z(" + std::to_string(index_in) + ") " + what_in),
          where(where_in),
          index(index_in),
          what_is_wrong(what_in) {}

    /// The same error for an entry that sits at `offset` in the caller's z.
    DecisionVectorError restated(const std::string& caller_where, long offset) const {
        return DecisionVectorError(caller_where + " (" + where + ")", index + offset,
                                   what_is_wrong);
    }

    std::string where;
    long index = 0;
    std::string what_is_wrong;
};

}  // namespace RAPTOR

#endif

#pragma once

#include <string>

namespace anchorlab {

/// Now, UTC, as ISO 8601 to the second ("2026-12-17T22:47:49Z"): the `created` of sidecars.
std::string utcTimestamp();

}  // namespace anchorlab

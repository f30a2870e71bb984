#pragma once

namespace relief::gl {

// Routes KHR_debug messages into relief::log (high severity as errors, notifications only at debug level).
void install_debug_output();

// Throws relief::Error if glGetError reports anything; `what` names the operation for the message.
void check_errors(const char* what);

}  // namespace relief::gl

#pragma once

namespace relief::gl {

// Routes KHR_debug messages into relief::log (high severity as errors, notifications only at debug level).
void install_debug_output();

// Throws relief::Error if glGetError reports anything; `what` names the operation for the message.
void check_errors(const char* what);

// Blocks until every command issued so far has finished: for timing, never in a frame loop.
void finish();

// Draws into the window's own framebuffer over its whole size.
void bind_window_framebuffer(int width, int height);

}  // namespace relief::gl

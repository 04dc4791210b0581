#pragma once
/// @file
/// What the CLI prints on stderr. While a command runs, status lines ("reachability map: ...")
/// and progress lines ("placement 3: coverage 41.0 % after 2.1 s") go to stderr; on a TTY the
/// progress line is rewritten in place. When a command fails, its last stderr line is the error,
/// one line: "placecover: error: WHAT" (bad input or usage, exit 2) or "placecover: internal
/// error: WHAT" (exit 3), with control characters and invalid UTF-8 escaped (\xNN). Scripts read
/// the last line of stderr (`tail -n 1`).

#include <string>
#include <string_view>

namespace placecover::app {

/// Prints @p line and a newline on stderr (ending an open progress line first).
void statusLine(const std::string& line);

/// On a TTY, rewrites the progress line with @p line (no newline until endProgress or the next
/// status line); otherwise prints it as a status line.
void progressLine(const std::string& line);

/// Ends an open progress line (a newline on a TTY); nothing when none is open.
void endProgress();

/// Prints the error line "placecover: @p kind: @p what" (kind "error" or "internal error"),
/// ending an open progress line first; @p what is made printable and kept on one line.
void errorLine(std::string_view kind, std::string_view what);

/// @p text with control characters (newlines too), DEL and bytes that are not valid UTF-8
/// written as \xNN, so it prints as one line of text.
std::string printableLine(std::string_view text);

}  // namespace placecover::app

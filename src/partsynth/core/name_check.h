#pragma once
/// The rule every shape, label, component and family name read from a file or request obeys:
/// valid UTF-8 without control or bidirectional-override characters, so a name prints, goes into
/// JSON and displays as what it is.
#include <string>
#include <string_view>

namespace partsynth {

/// Why `name` is not an acceptable name, or "" when it is. Refused: invalid UTF-8 (bad or
/// truncated sequences, overlong forms, surrogates, code points above U+10FFFF), control
/// characters (U+0000–U+001F, U+007F–U+009F; NUL included) and the bidirectional embedding,
/// override and isolate characters U+202A–U+202E and U+2066–U+2069 (which make a name display as
/// another). The problem names the byte offset, e.g. "byte 3 is not valid UTF-8".
std::string name_problem(std::string_view name);

/// `name` for messages: printable ASCII kept, every other byte of an invalid name written as
/// \xNN, cut after 60 bytes.
std::string printable_name(std::string_view name);

/// Throws InputError(file, element, "<what> '<printable name>' <problem>") when name_problem
/// finds a problem; `what` is e.g. "label name".
void check_name(std::string_view name, const std::string& file, const std::string& element,
                const std::string& what);

}  // namespace partsynth

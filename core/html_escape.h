#pragma once
// Escaping of user text (athlete names, labels, notes) for HTML element content and attribute
// values, shared by every HTML page skjump writes.
#include <string>

namespace skjump {

// & < > " ' become entities; everything else is copied.
std::string EscapeHtml(const std::string& text);

}  // namespace skjump

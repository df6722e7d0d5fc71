// Text that goes into XML (the MJCF scene) or HTML (the sweep report): escaping written once.
#pragma once

#include <string>

namespace inhand {

// `text` as the content of an XML/HTML attribute value or element: & < > " ' become entities,
// so names from a scenario, a URDF or a run never change the structure of the document; control
// characters, which XML 1.0 does not allow at all, become '?' (tab is kept)
std::string EscapeMarkup(const std::string& text);

}  // namespace inhand

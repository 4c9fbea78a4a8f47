#pragma once
// Translated texts of project validation problems (core/project/validation.h).
//
// Core produces each Problem with an English message template (Problem::text, placeholders
// %1..%9) and its arguments; the CLI prints the English message. The GUI translates the template
// through the catalogue in problem_text.cc (QT_TRANSLATE_NOOP in context "Problem", so lupdate
// collects the strings into translations/aerotri_de.ts) and then fills in the arguments.
// Arguments (numbers, names, nested messages of other modules such as PROJ errors) are not
// translated. A problem without a template shows its message as it is.

#include <QString>
#include <vector>

#include "core/project/validation.h"

namespace aerotri {
namespace gui {

// The problem's message in the current UI language.
QString ProblemMessage(const Problem& problem);
// The item kind ("image", "control point", ...) in the current UI language.
QString ProblemKind(const std::string& kind);
// Every template of the catalogue (English), for the test that it covers ProblemTexts().
std::vector<QString> ProblemCatalogue();

}  // namespace gui
}  // namespace aerotri

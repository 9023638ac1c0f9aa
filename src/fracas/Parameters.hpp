#pragma once
// Declaring and validating scene parameters. Every parameter is declared once, with its default, unit, range
// and documentation, in the valid list of the module that owns it; validation names the offending parameter and
// its sublist, and the same declarations generate docs/input.md.
#include <Teuchos_ParameterList.hpp>

#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace fracas::params {

using Teuchos::ParameterList;
constexpr double inf = std::numeric_limits<double>::infinity();

// Declarations. The unit goes in front of the documentation as "[unit]"; use "-" for dimensionless.
void addDouble(ParameterList& valid, const std::string& name, double defaultValue, const std::string& unit,
               const std::string& doc, double min = -inf, double max = inf);
void addInt(ParameterList& valid, const std::string& name, int defaultValue, const std::string& doc,
            int min = std::numeric_limits<int>::min(), int max = std::numeric_limits<int>::max());
void addBool(ParameterList& valid, const std::string& name, bool defaultValue, const std::string& doc);
void addString(ParameterList& valid, const std::string& name, const std::string& defaultValue,
               const std::string& doc, const std::vector<std::string>& choices = {});
void addDoubleArray(ParameterList& valid, const std::string& name, const std::string& unit,
                    const std::string& doc);
// A sublist whose content is validated by its owner (its documentation names the owner).
void addSublist(ParameterList& valid, const std::string& name, const std::string& doc);

// Checks that `given` (the sublist at path `where`, e.g. "Scene->Mesh") holds only parameters of `valid`, of
// the right type and in range, then fills in the defaults. Sublists are checked by name only: their owners
// validate their content. Throws InputError naming the parameter, the sublist and, for a near miss, the
// parameter that was probably meant.
void validate(ParameterList& given, const ParameterList& valid, const std::string& where);

// The names of a comma-separated string parameter ("a, b,c" -> {"a", "b", "c"}), blanks trimmed, empty items dropped.
std::vector<std::string> commaSeparated(const std::string& text);

// One "path->name = value" line per parameter of `list` and its sublists (path starting at `where`), sorted;
// doubles written exactly. Two lists that hold the same values give the same lines.
std::vector<std::string> flatten(const ParameterList& list, const std::string& where);

// Reads a scene: a missing file or malformed XML is an InputError that says so.
ParameterList readSceneFile(const std::string& path);

// Markdown table of a valid list (name, type, default, unit, range, meaning).
void writeMarkdown(std::ostream& out, const ParameterList& valid, const std::string& heading);

}  // namespace fracas::params

#include "fracas/SceneNumbers.hpp"

#include "fracas/Errors.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace fracas::params {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\n\r"), last = text.find_last_not_of(" \t\n\r");
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

// "" if `text` is a finite double, else why not.
std::string doubleProblem(const std::string& text) {
  const std::string t = trimmed(text);
  if (t.empty()) return "is empty, not a number";
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return "is not a number";
  if (!std::isfinite(value)) return "is not finite (beyond the range of a double)";
  return "";
}

std::string intProblem(const std::string& text) {
  const std::string t = trimmed(text);
  if (t.empty()) return "is empty, not an integer";
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(t.c_str(), &end, 10);
  if (end != t.c_str() + t.size()) return "is not an integer";
  if (errno == ERANGE || value < INT_MIN || value > INT_MAX) return "does not fit an int";
  return "";
}

// The items of "{a, b, c}".
std::vector<std::string> arrayItems(const std::string& text) {
  std::string t = trimmed(text);
  if (t.size() >= 2 && t.front() == '{' && t.back() == '}') t = t.substr(1, t.size() - 2);
  std::vector<std::string> items;
  if (trimmed(t).empty()) return items;
  std::stringstream in(t);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  return items;
}

void checkParameter(const Teuchos::XMLObject& p, const std::string& where) {
  if (!p.hasAttribute("type") || !p.hasAttribute("value")) return;  // Teuchos' reader reports these itself
  const std::string type = p.getAttribute("type"), value = p.getAttribute("value");
  const std::string name = p.hasAttribute("name") ? p.getAttribute("name") : "?";
  auto problemOf = [&](const std::string& elementType) -> std::string (*)(const std::string&) {
    if (elementType == "double" || elementType == "float") return doubleProblem;
    if (elementType == "int") return intProblem;
    return nullptr;
  };
  auto fail = [&](const std::string& shown, const std::string& problem) {
    throw InputError("parameter '" + name + "' in " + where + " = '" + shown + "' " + problem);
  };
  if (auto problem = problemOf(type)) {
    if (const std::string why = problem(value); !why.empty()) fail(value, why);
  } else if (type.rfind("Array(", 0) == 0 && type.back() == ')') {
    if (auto itemProblem = problemOf(type.substr(6, type.size() - 7)))
      for (const auto& item : arrayItems(value))
        if (const std::string why = itemProblem(item); !why.empty()) fail(trimmed(item), why + " (an item of " + value + ")");
  }
}

}  // namespace

void checkNumbers(const Teuchos::XMLObject& xml, const std::string& where) {
  for (int i = 0; i < xml.numChildren(); ++i) {
    const Teuchos::XMLObject& child = xml.getChild(i);
    if (child.getTag() == "Parameter") {
      checkParameter(child, where);
    } else if (child.getTag() == "ParameterList") {
      checkNumbers(child, where + "->" + (child.hasAttribute("name") ? child.getAttribute("name") : "?"));
    }
  }
}

}  // namespace fracas::params

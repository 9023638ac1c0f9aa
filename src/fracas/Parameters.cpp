#include "fracas/Parameters.hpp"

#include "fracas/Errors.hpp"
#include "fracas/SceneNumbers.hpp"

#include <Teuchos_FileInputSource.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Teuchos_XMLParameterListReader.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace fracas::params {

namespace {

std::string withUnit(const std::string& unit, const std::string& doc) { return "[" + unit + "] " + doc; }

// Levenshtein distance, to suggest the parameter a misspelled name meant.
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string suggestion(const std::string& name, const ParameterList& valid) {
  std::string best;
  size_t bestDistance = std::max<size_t>(3, name.size() / 3) + 1;
  for (auto it = valid.begin(); it != valid.end(); ++it) {
    const size_t d = editDistance(name, valid.name(it));
    if (d < bestDistance) {
      bestDistance = d;
      best = valid.name(it);
    }
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::string validNames(const ParameterList& valid) {
  std::string names;
  for (auto it = valid.begin(); it != valid.end(); ++it) names += (names.empty() ? "" : ", ") + valid.name(it);
  return names;
}

std::string typeName(const Teuchos::ParameterEntry& e) {
  if (e.isList()) return "ParameterList";
  return e.getAny(false).typeName();
}

std::string docOf(const Teuchos::ParameterEntry& e) { return e.docString(); }

// The shortest text that reads back as `v`: 1.0000001 stays 1.0000001 (a stream would print 1).
std::string exactText(double v) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, v);
  return std::string(text, result.ptr);
}

// Teuchos' exceptions start with its source file, line and the failed test; the reason is the last line.
std::string teuchosReason(const std::string& what) {
  std::stringstream in(what);
  std::string line, reason;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t") != std::string::npos) reason = line;
  if (reason.size() > 300) reason = reason.substr(0, 300) + "...";
  return reason;
}

}  // namespace

void addDouble(ParameterList& valid, const std::string& name, double defaultValue, const std::string& unit,
               const std::string& doc, double min, double max) {
  auto validator = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>(min, max));
  valid.set(name, defaultValue, withUnit(unit, doc), validator);
}

void addInt(ParameterList& valid, const std::string& name, int defaultValue, const std::string& doc, int min,
            int max) {
  auto validator = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>(min, max));
  valid.set(name, defaultValue, withUnit("-", doc), validator);
}

void addBool(ParameterList& valid, const std::string& name, bool defaultValue, const std::string& doc) {
  valid.set(name, defaultValue, withUnit("-", doc));
}

void addString(ParameterList& valid, const std::string& name, const std::string& defaultValue,
               const std::string& doc, const std::vector<std::string>& choices) {
  if (choices.empty()) {
    valid.set(name, defaultValue, withUnit("-", doc));
    return;
  }
  Teuchos::Array<std::string> values(choices.begin(), choices.end());
  valid.set(name, defaultValue, withUnit("-", doc), Teuchos::rcp(new Teuchos::StringValidator(values)));
}

void addDoubleArray(ParameterList& valid, const std::string& name, const std::string& unit,
                    const std::string& doc) {
  valid.set(name, Teuchos::Array<double>(), withUnit(unit, doc));
}

void addSublist(ParameterList& valid, const std::string& name, const std::string& doc) {
  valid.sublist(name, false, doc);
}

void validate(ParameterList& given, const ParameterList& valid, const std::string& where) {
  for (auto it = given.begin(); it != given.end(); ++it) {
    const std::string& name = given.name(it);
    const Teuchos::ParameterEntry& entry = given.entry(it);
    const Teuchos::ParameterEntry* expected = valid.getEntryPtr(name);
    if (!expected) {
      throw InputError("unknown parameter '" + name + "' in " + where + suggestion(name, valid) +
                       "; valid here: " + validNames(valid));
    }
    if (expected->isList() != entry.isList() ||
        (!entry.isList() && entry.getAny(false).type() != expected->getAny(false).type())) {
      // An integer written where a double is expected is harmless: promote it.
      if (!entry.isList() && entry.getAny(false).type() == typeid(int) &&
          expected->getAny(false).type() == typeid(double)) {
        given.set(name, static_cast<double>(Teuchos::getValue<int>(entry)));
      } else {
        throw InputError("parameter '" + name + "' in " + where + " has type " + typeName(entry) +
                         ", expected " + typeName(*expected));
      }
    }
    if (expected->isList()) continue;
    const Teuchos::ParameterEntry& checked = given.getEntry(name);
    if (auto range = Teuchos::rcp_dynamic_cast<const Teuchos::EnhancedNumberValidator<double>>(
            expected->validator())) {
      const double v = Teuchos::getValue<double>(checked);
      if (!std::isfinite(v))
        throw InputError("parameter '" + name + "' in " + where + " = " + exactText(v) + " is not finite");
      if (!(v >= range->getMin() && v <= range->getMax()))
        throw InputError("parameter '" + name + "' in " + where + " = " + exactText(v) + " is out of range [" +
                         exactText(range->getMin()) + ", " + exactText(range->getMax()) + "]");
    } else if (expected->validator()) {
      try {
        expected->validator()->validate(checked, name, where);
      } catch (const std::exception&) {
        std::ostringstream msg;
        msg << "parameter '" << name << "' in " << where << " has an invalid value '"
            << checked.getAny(false) << "'";
        if (auto strings = Teuchos::rcp_dynamic_cast<const Teuchos::StringValidator>(expected->validator())) {
          msg << "; allowed:";
          for (const auto& s : *strings->validStringValues()) msg << " " << s;
        } else if (auto ints = Teuchos::rcp_dynamic_cast<const Teuchos::EnhancedNumberValidator<int>>(
                       expected->validator())) {
          msg << "; range [" << ints->getMin() << ", " << ints->getMax() << "]";
        }
        throw InputError(msg.str());
      }
    }
  }
  for (auto it = valid.begin(); it != valid.end(); ++it) {
    const std::string& name = valid.name(it);
    if (!given.isParameter(name) && !valid.entry(it).isList()) given.setEntry(name, valid.entry(it));
  }
}

std::vector<std::string> commaSeparated(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    if (first != std::string::npos) names.push_back(item.substr(first, last - first + 1));
  }
  return names;
}

namespace {
void appendFlattened(const ParameterList& list, const std::string& where, std::vector<std::string>& lines) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string path = where + "->" + list.name(it);
    const auto& entry = list.entry(it);
    if (entry.isList()) {
      appendFlattened(Teuchos::getValue<ParameterList>(entry), path, lines);
      continue;
    }
    std::ostringstream value;
    if (entry.getAny(false).type() == typeid(double)) value << exactText(Teuchos::getValue<double>(entry));
    else value << entry.getAny(false);
    lines.push_back(path + " = " + value.str());
  }
}
}  // namespace

std::vector<std::string> flatten(const ParameterList& list, const std::string& where) {
  std::vector<std::string> lines;
  appendFlattened(list, where, lines);
  std::sort(lines.begin(), lines.end());
  return lines;
}

ParameterList readSceneFile(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) throw InputError("cannot open scene file '" + path + "'");
  Teuchos::XMLObject xml;
  try {
    xml = Teuchos::FileInputSource(path).getObject();
  } catch (const std::exception& e) {
    throw InputError("malformed XML in scene file '" + path + "': " + teuchosReason(e.what()));
  }
  if (xml.getTag() != "ParameterList")
    throw InputError("scene file '" + path + "' holds a <" + xml.getTag() + "> element, not a <ParameterList>");
  checkNumbers(xml, "Scene");
  try {
    return Teuchos::XMLParameterListReader().toParameterList(xml);
  } catch (const std::exception& e) {
    throw InputError("scene file '" + path + "' is not a valid parameter list: " + teuchosReason(e.what()));
  }
}

void writeMarkdown(std::ostream& out, const ParameterList& valid, const std::string& heading) {
  out << "\n### " << heading << "\n\n";
  bool any = false;
  for (auto it = valid.begin(); it != valid.end(); ++it) {
    const auto& e = valid.entry(it);
    if (e.isList()) continue;
    if (!any) out << "| parameter | type | default | unit | range / choices | meaning |\n|---|---|---|---|---|---|\n";
    any = true;
    std::string doc = docOf(e), unit = "-";
    if (doc.size() > 2 && doc[0] == '[') {
      const auto close = doc.find(']');
      unit = doc.substr(1, close - 1);
      doc = doc.substr(close + 2);
    }
    std::ostringstream range;
    if (auto d = Teuchos::rcp_dynamic_cast<const Teuchos::EnhancedNumberValidator<double>>(e.validator())) {
      range << "[" << d->getMin() << ", " << d->getMax() << "]";
    } else if (auto i = Teuchos::rcp_dynamic_cast<const Teuchos::EnhancedNumberValidator<int>>(e.validator())) {
      range << "[" << i->getMin() << ", " << i->getMax() << "]";
    } else if (auto s = Teuchos::rcp_dynamic_cast<const Teuchos::StringValidator>(e.validator())) {
      for (const auto& v : *s->validStringValues()) range << (range.tellp() > 0 ? ", " : "") << "`" << v << "`";
    }
    std::ostringstream value;
    value << e.getAny(false);
    out << "| `" << valid.name(it) << "` | " << typeName(e) << " | `" << value.str() << "` | " << unit << " | "
        << range.str() << " | " << doc << " |\n";
  }
  for (auto it = valid.begin(); it != valid.end(); ++it) {
    const auto& e = valid.entry(it);
    if (!e.isList()) continue;
    if (e.docString().size()) out << "\nSublist `" << valid.name(it) << "`: " << e.docString() << "\n";
  }
}

}  // namespace fracas::params

#pragma once
// Teuchos reads a number from XML with a stream and keeps whatever it got: "abc" becomes 0 and "1e400" inf,
// silently. Every number of a scene is therefore checked in the XML text first: it must parse completely, be
// finite and, for an int, fit.
#include <Teuchos_XMLObject.hpp>

#include <string>

namespace fracas::params {

// Throws InputError naming the parameter and its sublist path (starting at `where`, e.g. "Scene") for the
// first number in `xml` (a <ParameterList> element and everything below it) that is not a finite number.
void checkNumbers(const Teuchos::XMLObject& xml, const std::string& where);

}  // namespace fracas::params

#pragma once
// gmsh keeps global state, prints to the terminal and reports errors by throwing std::string (or, in places,
// only by logging them). A session opens gmsh quiet and single-threaded, turns every gmsh failure into an
// InputError naming the step, and always finalizes gmsh, also on error.
#include <functional>
#include <string>
#include <vector>

namespace fracas::mesh {

class GmshSession {
 public:
  explicit GmshSession(const std::string& modelName);
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

  // Runs gmsh calls; a thrown or logged gmsh error becomes InputError("<context>: <gmsh's message>").
  void run(const std::string& context, const std::function<void()>& calls);

 private:
  std::vector<std::string> newErrors();
  size_t logLinesSeen_ = 0;
};

}  // namespace fracas::mesh

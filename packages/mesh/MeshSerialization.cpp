#include "fracas/mesh/MeshSerialization.hpp"

#include "fracas/Errors.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace fracas::mesh {

namespace {

constexpr std::uint64_t formatTag = 0x4652414d45534831ULL;  // "FRAMESH1"

class Writer {
 public:
  template <class T>
  void put(const T* values, std::size_t count) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* bytes = reinterpret_cast<const char*>(values);
    bytes_.insert(bytes_.end(), bytes, bytes + count * sizeof(T));
  }
  void putCount(std::size_t n) {
    const std::uint64_t v = n;
    put(&v, 1);
  }
  template <class T>
  void putVector(const std::vector<T>& v) {
    putCount(v.size());
    put(v.data(), v.size());
  }
  void putEdgeSets(const std::map<std::string, std::vector<Edge>>& sets) {
    putCount(sets.size());
    for (const auto& [name, edges] : sets) {
      putCount(name.size());
      put(name.data(), name.size());
      putVector(edges);
    }
  }
  std::vector<char> take() { return std::move(bytes_); }

 private:
  std::vector<char> bytes_;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& bytes) : bytes_(bytes) {}
  template <class T>
  void get(T* values, std::size_t count) {
    if (count > (bytes_.size() - at_) / sizeof(T)) throw RunError("corrupt serialized mesh: truncated");
    std::memcpy(static_cast<void*>(values), bytes_.data() + at_, count * sizeof(T));
    at_ += count * sizeof(T);
  }
  std::size_t getCount() {
    std::uint64_t v = 0;
    get(&v, 1);
    return static_cast<std::size_t>(v);
  }
  template <class T>
  void getVector(std::vector<T>& v) {
    const std::size_t n = getCount();
    if (n > (bytes_.size() - at_) / sizeof(T)) throw RunError("corrupt serialized mesh: truncated");
    v.resize(n);
    get(v.data(), n);
  }
  void getEdgeSets(std::map<std::string, std::vector<Edge>>& sets) {
    const std::size_t n = getCount();
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<char> name;
      getVector(name);
      getVector(sets[std::string(name.begin(), name.end())]);
    }
  }
  bool atEnd() const { return at_ == bytes_.size(); }

 private:
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<char> serializeMesh(const MeshData& mesh) {
  Writer w;
  w.put(&formatTag, 1);
  w.putVector(mesh.nodes);
  w.putVector(mesh.triangles);
  w.putEdgeSets(mesh.boundaries);
  w.putEdgeSets(mesh.lines);
  return w.take();
}

MeshData deserializeMesh(const std::vector<char>& bytes) {
  Reader r(bytes);
  std::uint64_t tag = 0;
  r.get(&tag, 1);
  if (tag != formatTag) throw RunError("corrupt serialized mesh: wrong format tag");
  MeshData mesh;
  r.getVector(mesh.nodes);
  r.getVector(mesh.triangles);
  r.getEdgeSets(mesh.boundaries);
  r.getEdgeSets(mesh.lines);
  if (!r.atEnd()) throw RunError("corrupt serialized mesh: trailing bytes");
  return mesh;
}

}  // namespace fracas::mesh

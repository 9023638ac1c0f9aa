#pragma once
// Factories of physics modules, keyed by the scene sublist they read (Albany's provides/create pattern). The
// built-in packages register theirs; a host application may add its own before building a scene.
#include "fracas/Material.hpp"
#include "fracas/MeshData.hpp"
#include "fracas/Module.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fracas {

struct FactoryContext {
  const MeshData& mesh;  // the whole mesh (named boundaries and lines)
  const Material& material;
  const InitialStress& initialStress;
  // The modules the factories before this one created (registration order): a module that works with another
  // (the contact search with the damage zone's interfaces) finds it here.
  const std::vector<std::unique_ptr<Module>>* created = nullptr;
};

class ModuleFactory {
 public:
  virtual ~ModuleFactory() = default;
  virtual std::string key() const = 0;  // the scene sublist this factory reads
  virtual std::string description() const = 0;
  virtual bool alwaysPresent() const { return false; }  // created even when the scene has no such sublist
  // The documented parameters of the sublist, for validation and docs/input.md.
  virtual Teuchos::ParameterList validParameters() const = 0;
  // Where those parameters live, for docs/input.md ("Scene->Faults->(fault name)" for a list of named sublists).
  virtual std::string parameterPath() const { return "Scene->" + key(); }
  // Nested sublists the factory validates itself, as (path, valid parameters), for docs/input.md.
  virtual std::vector<std::pair<std::string, Teuchos::ParameterList>> nestedParameters() const { return {}; }
  // Before the mesh is partitioned: a module that changes the mesh (a fault splits its nodes) does it here.
  // Called only when the scene has the sublist; create() is called afterwards with the same sublist.
  virtual void prepareMesh(Teuchos::ParameterList& sublist, MeshData& mesh) const {}
  // Validates `sublist` (path "Scene->" + key()) and builds the modules it asks for (possibly none).
  virtual std::vector<std::unique_ptr<Module>> create(Teuchos::ParameterList& sublist,
                                                      const FactoryContext& context) const = 0;
};

class ModuleRegistry {
 public:
  void add(std::unique_ptr<ModuleFactory> factory);  // throws if the key is taken
  bool provides(const std::string& key) const;
  const ModuleFactory& factory(const std::string& key) const;
  // In registration order, which is the order modules add their forces.
  const std::vector<std::unique_ptr<ModuleFactory>>& factories() const { return factories_; }

 private:
  std::vector<std::unique_ptr<ModuleFactory>> factories_;
};

}  // namespace fracas

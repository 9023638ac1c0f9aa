#include "fracas/output/RunOnRoot.hpp"

#include "fracas/Errors.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <exception>
#include <string>

namespace fracas {
namespace {
enum Outcome : int { Success = 0, Input = 1, Run = 2, Other = 3 };
}

void runOnRoot(const Teuchos::Comm<int>& comm, const std::function<void()>& work) {
  int outcome = Success;
  std::string message;
  std::exception_ptr failure;
  if (comm.getRank() == 0) {
    try {
      work();
    } catch (const InputError& e) {
      outcome = Input, message = e.what(), failure = std::current_exception();
    } catch (const RunError& e) {
      outcome = Run, message = e.what(), failure = std::current_exception();
    } catch (const std::exception& e) {
      outcome = Other, message = e.what(), failure = std::current_exception();
    } catch (...) {
      outcome = Other, message = "unknown exception", failure = std::current_exception();
    }
  }
  Teuchos::broadcast(comm, 0, &outcome);
  if (outcome == Success) return;
  broadcastFromRoot(comm, message);
  if (failure) std::rethrow_exception(failure);
  if (outcome == Input) throw InputError(message);
  if (outcome == Run) throw RunError(message);
  throw std::runtime_error(message);
}

void broadcastFromRoot(const Teuchos::Comm<int>& comm, std::string& text) {
  int length = static_cast<int>(text.size());
  Teuchos::broadcast(comm, 0, &length);
  text.resize(length);
  if (length > 0) Teuchos::broadcast(comm, 0, length, text.data());
}

}  // namespace fracas

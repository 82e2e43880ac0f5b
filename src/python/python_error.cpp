#include "python/python_error.h"

#include <pybind11/eval.h>

#include "core/error.h"

namespace py = pybind11;

namespace jz::python {
namespace {

// The classes are defined in Python (plain attributes, a readable repr), once per module.
const char* kErrorClasses = R"PY(
class Error(Exception):
    """A jianzhi error: the same message, key path and class the command line reports.

    Attributes:
        message: the whole message, as the command line prints it.
        key: the key path of the scene it names ("placements[1].scale"), or None.
        code: the error code ("invalid argument", "parse error", "pattern does not fit", ...).
        error_class: "user" (input to fix), "environment" (a missing program or device) or "bug".
        exit_code: the command line's exit status for that class (2, 3 or 1).
    """

    def __init__(self, message, key=None, code="internal error", error_class="bug", exit_code=1):
        super().__init__(message)
        self.message = message
        self.key = key
        self.code = code
        self.error_class = error_class
        self.exit_code = exit_code


class InputError(Error, ValueError):
    """Input the user can fix: a bad scene, mesh or parameter, a region that cannot hold the
    pattern (the command line's exit status 2)."""


class EnvironmentFailure(Error, RuntimeError):
    """The environment: no Vulkan device, a missing program (exit status 3)."""


class InternalError(Error, RuntimeError):
    """A bug in jianzhi: a broken invariant, a solver failing on valid input (exit status 1)."""
)PY";

py::handle g_classes[3];  // user, environment, bug (module attributes, kept alive by it)

void setPythonError(const Error& e, const std::string& origin) {
  const ErrorClass c = e.errorClass();
  const int which = c == ErrorClass::User ? 0 : c == ErrorClass::Environment ? 1 : 2;
  const char* name = which == 0 ? "user" : which == 1 ? "environment" : "bug";
  const auto key = keyPathOf(e, origin);
  py::object cls = py::reinterpret_borrow<py::object>(g_classes[which]);
  py::object inst = cls(e.what(), key ? py::cast(*key) : py::none(), std::string(toString(e.code())), name,
                        exitCode(c));
  PyErr_SetObject(cls.ptr(), inst.ptr());
}

}  // namespace

std::optional<std::string> keyPathOf(const Error& e, const std::string& origin) {
  const ErrorContext& c = e.context();
  const std::string key = c.keyPath();
  if (key.empty()) return std::nullopt;
  if (!c.origin.empty() && !origin.empty() && c.origin != origin) return std::nullopt;
  return key;
}

Error keyedError(ErrorCode code, const std::string& origin, const std::string& key, const std::string& message) {
  ErrorContext where;
  where.origin = origin;
  where.key = key;
  return Error(code, message, std::move(where));
}

void registerErrors(py::module_& m) {
  py::exec(kErrorClasses, m.attr("__dict__"));
  g_classes[0] = m.attr("InputError");
  g_classes[1] = m.attr("EnvironmentFailure");
  g_classes[2] = m.attr("InternalError");
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    try {
      std::rethrow_exception(p);
    } catch (const OriginError& e) {
      setPythonError(e, e.origin());
    } catch (const Error& e) {
      setPythonError(e, "");
    }
  });
}

}  // namespace jz::python

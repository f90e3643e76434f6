// packsim.InputError: bad input (a scenario, a dump, an argument), carrying the message the
// CLI prints (file:line:column, the key, expected and found, a caret) and each problem apart.
#include "bindings.h"

#include "scenario/diagnostics.h"

namespace packsim::python {

namespace {

PyObject* g_input_error = nullptr;  // the class, owned by the module

void raise_input_error(const InputError& e) {
  std::string message = e.diagnostics.render();
  while (!message.empty() && message.back() == '\n') message.pop_back();
  py::list problems;
  for (const Diagnostic& d : e.diagnostics.errors()) {
    py::dict p;
    p["file"] = d.where.file;
    p["line"] = d.where.line;
    p["column"] = d.where.column;
    p["key"] = d.key;
    p["message"] = d.text();
    problems.append(p);
  }
  py::object error = py::reinterpret_borrow<py::object>(g_input_error)(message);
  error.attr("problems") = problems;
  PyErr_SetObject(g_input_error, error.ptr());
}

}  // namespace

void add_errors(py::module_& m) {
  g_input_error = PyErr_NewExceptionWithDoc(
      "packsim.InputError",
      "Bad input: the same message the packsim CLI prints before it exits with status 2 "
      "(file:line:column, the key, expected and found). `problems` lists each problem as a dict "
      "with file, line, column (0 where unknown), key and message.",
      PyExc_ValueError, nullptr);
  m.add_object("InputError", py::handle(g_input_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e);
    }
  });
}

}  // namespace packsim::python

// ggk's exceptions as Python's: bad arguments and bad file contents are ValueError, files that
// cannot be read or written OSError, numerical breakdowns ArithmeticError,
// requests over the memory budget MemoryError; the message is ggk's.

#include <filesystem>

#include "bindings.h"
#include "ggk/core/error.h"

namespace ggk::python {

void BindErrors(py::module_& m) {
  // Subclasses of the built-in exceptions, so `except ValueError` catches them too.
  static py::exception<ParseError> parse_error(m, "ParseError", PyExc_ValueError);
  static py::exception<NumericalError> numerical_error(m, "NumericalError", PyExc_ArithmeticError);
  parse_error.doc() =
      "A file or text ggk could not parse (a ValueError); the message starts with "
      "file:line:column.";
  numerical_error.doc() = "A computation produced a non-finite value (an ArithmeticError).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ParseError& e) {
      // A file that does not exist is an OSError (FileNotFoundError), whatever reads it.
      std::error_code error;
      if (e.line() == 0 && !e.file().empty() && !std::filesystem::exists(e.file(), error)) {
        PyErr_SetString(PyExc_FileNotFoundError, e.what());
      } else {
        PyErr_SetString(parse_error.ptr(), e.what());
      }
    } catch (const ResourceExhausted& e) {
      PyErr_SetString(PyExc_MemoryError, e.what());
    } catch (const InvalidArgument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const NumericalError& e) {
      PyErr_SetString(numerical_error.ptr(), e.what());
    } catch (const InternalError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace ggk::python

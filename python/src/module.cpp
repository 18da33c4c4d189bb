// nspg._nspg: the library's types and calls, wrapped by the nspg package (python/nspg/).
// nspg::Error becomes nspg.Error (a ValueError) with the C++ message; nspg::Cancelled
// becomes nspg.Cancelled.

#include "bindings.hpp"
#include "nspg/core/cancellation.hpp"
#include "nspg/core/error.hpp"

NB_MODULE(_nspg, m) {
  namespace nb = nanobind;
  m.doc() = "nspg: the null-space posture generator (C++ library bindings)";
#ifdef NSPG_VERSION
  m.attr("__version__") = NSPG_VERSION;
#endif
  nb::exception<nspg::Error> error(m, "Error", PyExc_ValueError);
  nb::exception<nspg::Cancelled>(m, "Cancelled", error);
  nspg::python::bindRobot(m);
  nspg::python::bindGenerator(m);
  nspg::python::bindTransitions(m);
  nspg::python::bindRun(m);
  nspg::python::bindTrajectory(m);
}

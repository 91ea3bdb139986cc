/// \file
/// The Python module `shockchain` (docs/python.md): contact(), run(), audit().
#include "binding.hpp"

#include "shockchain/version.hpp"

PYBIND11_MODULE(shockchain, m)
{
    namespace py = pybind11;
    m.doc() = "shockchain: the reference contact law and chain of Shoaib & Kari (2011), doi:10.1155/2011/123695";
    m.attr("__version__") = shockchain::version;
    m.attr("precisions") = py::make_tuple("double", "long-double", "float128", "mp50");
    shockchain::python::register_errors();
    shockchain::python::bind_contact(m);
    shockchain::python::bind_audit(m);
    shockchain::python::bind_run(m);
}

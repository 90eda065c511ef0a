#include "convert.hpp"
#include "ndacatch/grasp/contact.hpp"

namespace py = pybind11;
using namespace ndacatch;

void init_contact(py::module_& m) {
  py::enum_<ContactModel>(m, "ContactModel",
                          "Contact model of one finger contact (seed 001, section 2). The value is "
                          "the number of rows it contributes in a spatial grasp.")
      .value("FRICTIONLESS", ContactModel::Frictionless, "Frictionless point contact: 1 row.")
      .value("HARD_FINGER", ContactModel::HardFinger, "Point contact with friction: 3 rows.")
      .value("SOFT_FINGER", ContactModel::SoftFinger,
             "Soft finger: friction plus the moment about the normal: 4 rows.");

  m.def(
      "contact_rows",
      [](const py::handle& model, bool planar) {
        return contact_rows(py_convert::models(model, 1).front(), planar);
      },
      py::arg("model"), py::arg("planar") = false,
      "Rows of lambda_i / v_si for a contact model: 1, 3, 4 spatially; 1, 2, 3 in the plane.");

  m.def(
      "contact_frame",
      [](const py::handle& normal) { return contact_frame(py_convert::vector(normal, "normal", 3)); },
      py::arg("normal"),
      "Contact frame (3, 3) as columns [x, y, z]: x the unit inward normal (into the object),\n"
      "y and z in the tangent plane, right-handed; the same normal always gives the same frame.\n"
      "Raises ValueError for a zero, NaN or infinite normal.");
}

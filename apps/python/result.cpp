// whip.Result: what every call that returns several quantities gives back. A
// read-only mapping (collections.abc.Mapping: r['L_star'], keys, items, len,
// `in`, dict(r)) that also reads as attributes (r.L_star) and has a short repr
// (arrays by shape, numbers in full). The keys are the library's names, the
// same as the CLI's --json (docs/python.md has the table where they differ).
// The library serialises each result once (optimize/result_json.hpp,
// apps/studies/study_json.hpp); the Result is built from that JSON by one
// generic converter, so Python and --json share their keys.
#include <algorithm>
#include <vector>

#include <fmt/format.h>
#include <pybind11/eigen.h>

#include "apps/python/module.hpp"

namespace whip::python {
namespace {

struct Result {
  std::string kind;
  py::dict items;
};

// One value in a repr: a small array in full, a larger one by its shape; a nested result as itself.
std::string short_repr(const py::handle& value) {
  if (py::hasattr(value, "shape") && py::hasattr(value, "size")) {
    const auto size = value.attr("size").cast<long>();
    if (size > 6) return fmt::format("array(shape={})", py::str(value.attr("shape")).cast<std::string>());
    return py::str(value.attr("tolist")()).cast<std::string>();
  }
  if (py::isinstance<py::list>(value) && py::len(value) > 6) return fmt::format("[... {} items]", py::len(value));
  return py::repr(value).cast<std::string>();
}

std::string repr(const Result& r) {
  std::string out = r.kind + "(";
  bool first = true;
  for (const auto& [key, value] : r.items) {
    out += fmt::format("{}{}={}", first ? "" : ", ", py::str(key).cast<std::string>(), short_repr(value));
    first = false;
  }
  return out + ")";
}

// One JSON value as Python: an object as a dict, an array of numbers (not all
// integers) as a numpy array, any other array as a list; NaN stays NaN.
py::object to_python(const nlohmann::json& j) {
  using T = nlohmann::json::value_t;
  switch (j.type()) {
    case T::object: {
      py::dict d;
      for (const auto& [key, value] : j.items()) d[py::str(key)] = to_python(value);
      return std::move(d);
    }
    case T::array: {
      const bool numbers = !j.empty() && std::all_of(j.begin(), j.end(), [](const auto& v) { return v.is_number(); });
      const bool integers = std::all_of(j.begin(), j.end(), [](const auto& v) { return v.is_number_integer(); });
      if (numbers && !integers) {
        const std::vector<double> v = j.get<std::vector<double>>();
        return py::cast(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()))));
      }
      py::list l;
      for (const auto& v : j) l.append(to_python(v));
      return std::move(l);
    }
    case T::string: return py::str(j.get<std::string>());
    case T::boolean: return py::bool_(j.get<bool>());
    case T::number_integer: return py::int_(j.get<long long>());
    case T::number_unsigned: return py::int_(j.get<unsigned long long>());
    case T::number_float: return py::float_(j.get<double>());
    default: return py::none();
  }
}

}  // namespace

py::object make_result(const std::string& kind, py::dict items) { return py::cast(Result{kind, std::move(items)}); }

py::dict json_items(const nlohmann::json& j) { return to_python(j).cast<py::dict>(); }

py::object json_result(const std::string& kind, const nlohmann::json& j) { return make_result(kind, json_items(j)); }

py::object provenance_result(const Provenance& p) { return json_result("Provenance", to_json(p)); }

void bind_result(py::module_& m) {
  py::class_<Result> cls(m, "Result",
                         "The quantities of one result: a read-only mapping (r['L_star'], keys(), dict(r)) whose "
                         "keys also read as attributes (r.L_star).");
  cls.def("__getitem__", [](const Result& r, const py::object& key) -> py::object { return r.items[key]; })
      .def("__getattr__",
           [](const Result& r, const std::string& name) -> py::object {
             if (!r.items.contains(name))
               throw py::attribute_error(fmt::format("{} has no '{}': its keys are {}", r.kind, name,
                                                     py::str(py::list(r.items.attr("keys")())).cast<std::string>()));
             return r.items[name.c_str()];
           })
      .def("__iter__", [](const Result& r) { return py::iter(r.items); })
      .def("__len__", [](const Result& r) { return py::len(r.items); })
      .def("__contains__", [](const Result& r, const py::object& key) { return r.items.contains(key); })
      .def("keys", [](const Result& r) { return r.items.attr("keys")(); })
      .def("values", [](const Result& r) { return r.items.attr("values")(); })
      .def("items", [](const Result& r) { return r.items.attr("items")(); })
      .def("get", [](const Result& r, const py::object& key, const py::object& fallback) -> py::object {
             return r.items.contains(key) ? py::object(r.items[key]) : fallback;
           }, py::arg("key"), py::arg("default") = py::none())
      .def("to_dict", [](const Result& r) { return py::dict(r.items); }, "A plain dict of the same items (a copy).")
      .def("__dir__", [](const Result& r) { return py::list(r.items.attr("keys")()); })
      .def_property_readonly("kind", [](const Result& r) { return r.kind; }, "what this result is, e.g. 'TaskEvaluation'")
      .def("__repr__", &repr);
  py::module_::import("collections.abc").attr("Mapping").attr("register")(cls);
}

}  // namespace whip::python

// Loading domains and problems from files or strings, and building a problem in code over a
// parsed domain (planner::make_problem). Raises ParseError / FileError (errors.hpp).

#include "problem.hpp"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <tuple>

#include "bindings.hpp"
#include "lookahead/grammar/parser.hpp"
#include "lookahead/support/input_file.hpp"

namespace py = pybind11;

namespace lookahead::python {

namespace {

grammar::ParseOptions parse_options(bool strict) {
  grammar::ParseOptions options;
  options.strict = strict;
  return options;
}

Domain load_domain(const std::string& path, bool strict) {
  support::check_input_file(path);
  auto parsed = translate_errors(InputErrorKind::Parse, {}, [&] {
    return grammar::parse_domain_file(path, parse_options(strict));
  });
  return Domain{std::move(parsed.domain), std::move(parsed.warnings), {}};
}

Domain parse_domain(const std::string& text, const std::string& label, bool strict) {
  SourceTexts sources{{label, text}};
  auto parsed = translate_errors(InputErrorKind::Parse, sources, [&] {
    return grammar::parse_domain(text, label, parse_options(strict));
  });
  return Domain{std::move(parsed.domain), std::move(parsed.warnings), std::move(sources)};
}

Problem load_problem(const std::string& domain_path, const std::string& problem_path, bool strict) {
  support::check_input_file(domain_path);
  support::check_input_file(problem_path);
  return Problem{translate_errors(InputErrorKind::Parse, {},
                                  [&] {
                                    return planner::load_files(domain_path, problem_path,
                                                               parse_options(strict));
                                  }),
                 {}};
}

Problem parse_problem(const std::string& domain_text, const std::string& problem_text,
                      bool strict) {
  // planner::load_strings labels the two texts "<domain>" and "<problem>".
  SourceTexts sources{{"<domain>", domain_text}, {"<problem>", problem_text}};
  return Problem{translate_errors(InputErrorKind::Parse, sources,
                                  [&] {
                                    return planner::load_strings(domain_text, problem_text,
                                                                 parse_options(strict));
                                  }),
                 sources};
}

using RawAtom = std::tuple<std::string, std::vector<std::string>, bool>;

std::vector<planner::AtomSpec> atom_specs(const std::vector<RawAtom>& atoms) {
  std::vector<planner::AtomSpec> specs;
  for (const auto& [predicate, arguments, negated] : atoms) {
    specs.push_back(planner::AtomSpec{predicate, arguments, negated});
  }
  return specs;
}

Problem make_problem(const Domain& domain, const std::string& name,
                     const std::vector<std::pair<std::string, std::string>>& objects,
                     const std::vector<RawAtom>& init, const std::vector<RawAtom>& goal) {
  std::vector<planner::ObjectSpec> object_specs;
  for (const auto& [object, type] : objects) object_specs.push_back(planner::ObjectSpec{object, type});
  return Problem{translate_errors(InputErrorKind::Parse, domain.sources,
                                  [&] {
                                    return planner::make_problem(domain.ast, name, object_specs,
                                                                 atom_specs(init), atom_specs(goal));
                                  }),
                 domain.sources};
}

template <typename Declarations>
std::vector<std::string> names_of(const Declarations& declarations) {
  std::vector<std::string> names;
  for (const auto& declaration : declarations) names.push_back(declaration.name);
  return names;
}

void bind_classes(py::module_& module) {
  py::class_<Domain>(module, "Domain", "A parsed and checked PDDL domain.")
      .def_property_readonly("name", [](const Domain& d) { return d.ast.name; })
      .def_property_readonly("requirements", [](const Domain& d) { return names_of(d.ast.requirements); })
      .def_property_readonly("types", [](const Domain& d) { return names_of(d.ast.types); })
      .def_property_readonly("predicates", [](const Domain& d) { return names_of(d.ast.predicates); })
      .def_property_readonly("actions", [](const Domain& d) { return names_of(d.ast.actions); })
      .def_readonly("warnings", &Domain::warnings)
      .def("__repr__", [](const Domain& d) { return "<lookahead.Domain " + d.ast.name + ">"; });
  py::class_<Problem>(module, "Problem", "A checked planning problem over its domain.")
      .def_property_readonly("name", [](const Problem& p) { return p.planning.problem.name; })
      .def_property_readonly("domain_name", [](const Problem& p) { return p.planning.domain.name; })
      .def_property_readonly("objects", [](const Problem& p) { return names_of(p.planning.problem.objects); })
      .def_property_readonly("warnings", [](const Problem& p) { return p.planning.warnings; })
      .def("__repr__", [](const Problem& p) {
        return "<lookahead.Problem " + p.planning.problem.name + " of " + p.planning.domain.name + ">";
      });
}

}  // namespace

void bind_problem(py::module_& module) {
  bind_classes(module);
  module.def("load_domain", &load_domain, py::arg("path"), py::kw_only(), py::arg("strict") = false,
             "Parses and checks a domain file.");
  module.def("parse_domain", &parse_domain, py::arg("text"), py::kw_only(),
             py::arg("name") = "<domain>", py::arg("strict") = false,
             "Parses and checks a domain given as text; `name` labels error locations.");
  module.def("load_problem", &load_problem, py::arg("domain_path"), py::arg("problem_path"),
             py::kw_only(), py::arg("strict") = false, "Parses and checks a domain and a problem file.");
  module.def("parse_problem", &parse_problem, py::arg("domain_text"), py::arg("problem_text"),
             py::kw_only(), py::arg("strict") = false,
             "Parses and checks a domain and a problem given as text.");
  module.def("_make_problem", &make_problem, py::arg("domain"), py::arg("name"), py::arg("objects"),
             py::arg("init"), py::arg("goal"),
             "objects: [(name, type)]; init, goal: [(predicate, [args], negated)].");
}

}  // namespace lookahead::python

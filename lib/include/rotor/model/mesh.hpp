#pragma once
#include <cstddef>
#include <vector>

#include "rotor/model/rotor.hpp"

namespace rotor {

// One uniform beam element of the mesh: a section, or one of its equal subdivisions.
struct Element {
  // Equal parts the element stands for: the section's `elements` when the element is a whole
  // section (Discretization::kSections), else 1. Shapes are sampled per part, so that a section
  // is sampled as densely whichever way it is discretized.
  int parts = 1;
  std::size_t section = 0;         // 0-based section it belongs to
  std::size_t left_node = 0;       // 0-based mesh node at its left end (right = left + 1)
  double length = 0.0;             // [m]
  double bending_stiffness = 0.0;  // EI [N m^2]
  double mass_per_length = 0.0;    // rho A [kg/m]
  double z_left = 0.0;             // axial position of the left end [m]
};

// The speed-independent discretization of a rotor: elements, mesh nodes and the mesh node of
// every user node. Built once per rotor; every analysis works on it.
struct Mesh {
  std::vector<Element> elements;
  std::vector<double> node_positions;          // z of each mesh node [m]
  std::vector<std::size_t> mesh_node_of_user;  // user node -> mesh node

  std::size_t mesh_node_count() const { return node_positions.size(); }
  std::size_t dof_count() const;
};

// How the sections of a rotor become beam elements.
enum class Discretization {
  // One exact element per section. The exact element (thesis section 4) is the exact solution of
  // a uniform beam of any length, so a section needs no subdivision: the results at the user
  // nodes are those of any subdivision, and the system stays small and well conditioned however
  // many elements the case asks for (subdividing a section into n elements makes the assembled
  // matrix's condition number grow as n^4, the discrete biharmonic). Points inside a section
  // come from the exact element shape (element_shape.hpp). Every exact analysis uses this.
  kSections,
  // Each section into its `elements` equal elements: the finite element path, whose accuracy
  // needs them, and the exact path where a section must be split (a shape at an element pole).
  kElements,
};

// The mesh of `rotor` (which must be valid) for `discretization`.
Mesh build_mesh(const Rotor& rotor, Discretization discretization);

}  // namespace rotor

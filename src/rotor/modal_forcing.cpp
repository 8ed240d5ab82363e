// Projection of the element loads on the mode shapes (conventions in rotor/modal_forcing.hpp).
#include "rotorsim/rotor/modal_forcing.hpp"

#include "rotorsim/core/errors.hpp"

#include <cmath>
#include <cstring>
#include <string>

namespace rotorsim::rotor {

namespace {

const char* dof_name(std::size_t d) { return d == 0 ? "flap" : d == 1 ? "lag" : "torsion"; }

}  // namespace

ModalForcing::ModalForcing(std::size_t n_blades, const std::vector<double>& weight_m, const blade::ShapeTable& flap,
                           const blade::ShapeTable& lag, const blade::ShapeTable& torsion)
    : n_blades_(n_blades), n_elements_(weight_m.size()) {
  if (n_blades_ == 0) throw InputError("modal forcing: expected at least one blade");
  if (n_elements_ == 0) throw InputError("modal forcing: expected at least one station weight");
  for (double w : weight_m)
    if (!std::isfinite(w) || w < 0.0) throw InputError("modal forcing: station weights must be finite and >= 0");
  const std::array<const blade::ShapeTable*, 3> tables{&flap, &lag, &torsion};
  for (std::size_t d = 0; d < 3; ++d) {
    const blade::ShapeTable& t = *tables[d];
    const std::string who = std::string("modal forcing: ") + dof_name(d) + " shape table: ";
    if (t.r_m.size() != n_elements_ || static_cast<std::size_t>(t.value.rows()) != n_elements_)
      throw InputError(who + "expected " + std::to_string(n_elements_) + " stations (one per weight), got " +
                       std::to_string(t.r_m.size()) + " stations and " + std::to_string(t.value.rows()) + " rows");
    for (std::size_t j = 0; j < n_elements_; ++j)
      if (t.r_m[j] != flap.r_m[j])
        throw InputError(who + "station " + std::to_string(j) + " differs from the flap table's");
    n_modes_[d] = static_cast<std::size_t>(t.value.cols());
    offset_[d] = modes_per_blade_;
    modes_per_blade_ += n_modes_[d];
  }
  weighted_shape_.resize(modes_per_blade_ * n_elements_);
  for (std::size_t d = 0; d < 3; ++d)
    for (std::size_t j = 0; j < n_elements_; ++j)
      for (std::size_t k = 0; k < n_modes_[d]; ++k)
        weighted_shape_[offset_[d] * n_elements_ + j * n_modes_[d] + k] =
            weight_m[j] * tables[d]->value(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k));
}

namespace {

#if defined(__SSE2__)
typedef double v2d __attribute__((vector_size(16)));

// 2P modes from k of one DOF: the sums over the stations held in P vector registers (two modes each),
// each mode still summed over the stations in order from 0 and then signed, as the scalar loop below.
template <int P>
inline void modes_in_registers(const double* ws, const double* g, std::size_t ne, std::size_t nk, std::size_t k,
                               double sign, double* q) {
  v2d acc[P];
  for (int c = 0; c < P; ++c) acc[c] = v2d{0.0, 0.0};
  for (std::size_t j = 0; j < ne; ++j) {
    const double gj = g[j];
    const v2d gv{gj, gj};
    for (int c = 0; c < P; ++c) {
      v2d w;
      std::memcpy(&w, ws + j * nk + k + 2 * static_cast<std::size_t>(c), sizeof w);
      acc[c] += w * gv;
    }
  }
  const v2d sv{sign, sign};
  for (int c = 0; c < P; ++c) {
    const v2d r = acc[c] * sv;
    std::memcpy(q + k + 2 * static_cast<std::size_t>(c), &r, sizeof r);
  }
}
#endif

}  // namespace

void ModalForcing::generalised_forces(ElementVectorsIn f_A_N_m, ElementVectorsIn m_A_Nm_m, double* Q) const noexcept {
  const std::size_t ne = n_elements_;
  for (std::size_t i = 0; i < n_blades_; ++i) {
    // The load of each DOF along its positive displacement (header): f_z, -f_y (lag back), m_x.
    const double* drive[3] = {f_A_N_m.z + i * ne, f_A_N_m.y + i * ne, m_A_Nm_m.x + i * ne};
    const double sign[3] = {1.0, -1.0, 1.0};
    for (std::size_t d = 0; d < 3; ++d) {
      // Q_k = sign sum_j ws_jk g_j, each mode summed over the stations in order. Up to 8 modes at a time
      // in registers (the modes' sums are independent: no mode waits on another), the rest one by one.
      const std::size_t nk = n_modes_[d];
      double* q = Q + index(i, static_cast<blade::Dof>(d), 0);
      // data() + offset, not &v[offset]: with no modes (rigid blades) the vector is empty and operator[] is undefined
      // behaviour even when nothing is read (found by the full asan run).
      const double* ws = weighted_shape_.data() + offset_[d] * ne;
      const double* g = drive[d];
      std::size_t k = 0;
#if defined(__SSE2__)
      for (; k + 8 <= nk; k += 8) modes_in_registers<4>(ws, g, ne, nk, k, sign[d], q);
      if (k + 6 <= nk) modes_in_registers<3>(ws, g, ne, nk, k, sign[d], q), k += 6;
      if (k + 4 <= nk) modes_in_registers<2>(ws, g, ne, nk, k, sign[d], q), k += 4;
      if (k + 2 <= nk) modes_in_registers<1>(ws, g, ne, nk, k, sign[d], q), k += 2;
#endif
      for (; k < nk; ++k) {
        double sum = 0.0;
        for (std::size_t j = 0; j < ne; ++j) sum += ws[j * nk + k] * g[j];
        q[k] = sum * sign[d];
      }
    }
  }
}

}  // namespace rotorsim::rotor

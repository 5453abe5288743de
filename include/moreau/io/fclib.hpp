// SPDX-License-Identifier: MIT
// FCLIB (Acary, Brémond, Koziara, Pérignon 2014; fclib.h) frictional contact problems in
// HDF5, read and written with the HDF5 C API. Local form: W, q, μ. Global form: M v = H r + f,
// u = Hᵀ v + w, condensed on reading to W = Hᵀ M⁻¹ H, q = Hᵀ M⁻¹ f + w (M must be SPD; sparse
// LDLᵀ). Sparse matrices are {m, n, nz, nzmax, p, i, x}: compressed columns when nz = −1,
// compressed rows when nz = −2, else nz triplets (row i[k], column p[k], value x[k]).
//
// Only with HDF5: the body below exists when MOREAU_HAS_HDF5 is defined (CMake target
// moreau::hdf5). Without it the header declares only `fclib_available = false`.
#pragma once

#if defined(MOREAU_HAS_HDF5)

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <hdf5.h>

#include <moreau/core/error.hpp>
#include <moreau/contact/local_problem.hpp>

namespace moreau::io {

/// True: this build reads and writes FCLIB files.
inline constexpr bool fclib_available = true;

/// Which of FCLIB's two formulations a file held.
enum class fclib_formulation {
  local,   ///< /fclib_local: W, q, μ
  global,  ///< /fclib_global: M, H, f, w, μ (condensed to local on reading)
};

/// FCLIB's /…/info group: free text about where the problem comes from.
struct fclib_info {
  std::string title;        ///< short name, e.g. "Box_stacks"
  std::string description;  ///< origin of the problem (code, scene)
  std::string math_info;    ///< remarks on the maths (conditioning, rank), often empty
};

/// One FCLIB /solution or /guesses/<k> entry.
struct fclib_solution {
  Eigen::VectorXd global_velocity;  ///< v, one per DOF (global form only, else empty) [m/s]
  Eigen::VectorXd local_velocity;   ///< u = W r + q, 3 per contact (may be empty) [m/s]
  Eigen::VectorXd reaction;         ///< r, 3 per contact, (n, t, s) [N s]
};

/// The global-form data as stored: M v = H r + f, u = Hᵀ v + w.
struct fclib_global_data {
  Eigen::SparseMatrix<double> mass;        ///< M, DOFs × DOFs, symmetric positive definite [kg]
  Eigen::SparseMatrix<double> constraint;  ///< H, DOFs × 3n (columns in contact order) [-]
  Eigen::VectorXd momentum;                ///< f, one per DOF (M v_free) [N s]
  Eigen::VectorXd offset;                  ///< w, 3 per contact [m/s]
};

/// Everything an FCLIB file holds; `problem` is always the local form.
struct fclib_problem {
  fclib_formulation formulation = fclib_formulation::local;  ///< what the file held
  int space_dimension = 3;                                    ///< spacedim; only 3 is read [-]
  contact::local_problem problem;                             ///< W, q, μ (condensed when global)
  std::optional<fclib_global_data> global;                    ///< M, H, f, w when the file was global
  std::optional<fclib_info> info;                             ///< /…/info when present
  std::optional<fclib_solution> solution;                     ///< /solution when present (not always a reference)
  std::vector<fclib_solution> guesses;                        ///< /guesses/1 … /guesses/K
};

namespace detail {

/// Owns one HDF5 identifier and closes it with the matching H5?close.
class hdf5_handle {
 public:
  hdf5_handle(hid_t id, herr_t (*close)(hid_t)) noexcept : id_(id), close_(close) {}
  hdf5_handle(hdf5_handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  hdf5_handle(const hdf5_handle&) = delete;
  hdf5_handle& operator=(const hdf5_handle&) = delete;
  hdf5_handle& operator=(hdf5_handle&&) = delete;
  ~hdf5_handle() {
    if (id_ >= 0) close_(id_);
  }
  [[nodiscard]] hid_t get() const noexcept { return id_; }
  [[nodiscard]] bool valid() const noexcept { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

/// Silences HDF5's automatic error printing while alive (we report errors ourselves).
class hdf5_quiet {
 public:
  hdf5_quiet() noexcept {
    H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  hdf5_quiet(const hdf5_quiet&) = delete;
  hdf5_quiet& operator=(const hdf5_quiet&) = delete;
  ~hdf5_quiet() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

/// Context of the file being read or written, for error messages.
struct hdf5_context {
  std::string_view where;      ///< API entry point, e.g. "moreau::io::read_fclib"
  std::string file;            ///< path as given
  std::uintmax_t file_bytes = 0;  ///< size of the file read (0 when writing: no bound)
};

/// True when every component of the relative path `name` exists below `location`.
[[nodiscard]] inline bool exists(hid_t location, const std::string& name) {
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = name.find('/', start);
    const std::string prefix = name.substr(0, slash);
    if (H5Lexists(location, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
    start = slash + 1;
  }
}

[[nodiscard]] inline hdf5_handle open_dataset(hid_t location, const std::string& name, const hdf5_context& ctx) {
  hdf5_handle d(exists(location, name) ? H5Dopen2(location, name.c_str(), H5P_DEFAULT) : hid_t(-1), H5Dclose);
  require(d.valid(), ctx.where, "FCLIB file lacks the dataset " + name + " (file)", ctx.file);
  return d;
}

[[nodiscard]] inline std::size_t element_count(hid_t dataset) {
  const hdf5_handle space(H5Dget_space(dataset), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  return n > 0 ? std::size_t(n) : 0;
}

/// All elements of a numeric dataset, converted by HDF5 to the memory type `type`.
template <class T>
[[nodiscard]] std::vector<T> read_array(hid_t location, const std::string& name, hid_t type, const hdf5_context& ctx) {
  const hdf5_handle d = open_dataset(location, name, ctx);
  const std::size_t count = element_count(d.get());
  // A damaged header can declare any extent: an uncompressed dataset cannot hold more bytes than
  // the file, and FCLIB files are not compressed (1 024 is left for a chunked, deflated one).
  const hdf5_handle file_type(H5Dget_type(d.get()), H5Tclose);
  const std::size_t element_bytes = std::max<std::size_t>(1, file_type.valid() ? H5Tget_size(file_type.get()) : 1);
  require(ctx.file_bytes == 0 || count / 1024 <= ctx.file_bytes / element_bytes, ctx.where,
          "FCLIB dataset " + name + " declares more elements than the file can hold (file)", ctx.file);
  std::vector<T> values(count);
  if (!values.empty())
    require(H5Dread(d.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0, ctx.where,
            "cannot read FCLIB dataset " + name + " (file)", ctx.file);
  return values;
}

[[nodiscard]] inline std::vector<long long> read_integers(hid_t location, const std::string& name,
                                                          const hdf5_context& ctx) {
  return read_array<long long>(location, name, H5T_NATIVE_LLONG, ctx);
}

[[nodiscard]] inline long long read_integer(hid_t location, const std::string& name, const hdf5_context& ctx) {
  const std::vector<long long> v = read_integers(location, name, ctx);
  require(!v.empty(), ctx.where, "FCLIB dataset " + name + " is empty (file)", ctx.file);
  return v.front();
}

[[nodiscard]] inline Eigen::VectorXd read_vector(hid_t location, const std::string& name, const hdf5_context& ctx) {
  const std::vector<double> v = read_array<double>(location, name, H5T_NATIVE_DOUBLE, ctx);
  Eigen::VectorXd out(Eigen::Index(v.size()));
  for (std::size_t k = 0; k < v.size(); ++k) out[Eigen::Index(k)] = v[k];
  return out;
}

/// A string dataset, fixed-length (as fclib writes them) or variable-length; text after the
/// first NUL is dropped.
[[nodiscard]] inline std::string read_string(hid_t location, const std::string& name, const hdf5_context& ctx) {
  const hdf5_handle d = open_dataset(location, name, ctx);
  const hdf5_handle file_type(H5Dget_type(d.get()), H5Tclose);
  require(H5Tget_class(file_type.get()) == H5T_STRING, ctx.where, "FCLIB dataset " + name + " must be a string (file)",
          ctx.file);
  std::string text;
  if (H5Tis_variable_str(file_type.get()) > 0) {
    const hdf5_handle memory_type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory_type.get(), H5T_VARIABLE);
    char* buffer = nullptr;
    require(element_count(d.get()) == 1 &&
                H5Dread(d.get(), memory_type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &buffer) >= 0,
            ctx.where, "cannot read FCLIB string " + name + " (file)", ctx.file);
    if (buffer) {
      text = buffer;
      H5free_memory(buffer);
    }
  } else {
    const std::size_t size = H5Tget_size(file_type.get());
    const hdf5_handle memory_type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory_type.get(), size);
    std::vector<char> buffer(size * std::max<std::size_t>(1, element_count(d.get())) + 1, '\0');
    require(H5Dread(d.get(), memory_type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) >= 0, ctx.where,
            "cannot read FCLIB string " + name + " (file)", ctx.file);
    text.assign(buffer.data(), size);
    text.resize(text.find('\0') == std::string::npos ? text.size() : text.find('\0'));
  }
  return text;
}

/// An FCLIB sparse matrix group {m, n, nz, nzmax, p, i, x} (see the file header).
[[nodiscard]] inline Eigen::SparseMatrix<double> read_sparse(hid_t location, const std::string& name,
                                                             const hdf5_context& ctx) {
  const long long rows = read_integer(location, name + "/m", ctx);
  const long long cols = read_integer(location, name + "/n", ctx);
  const long long nz = read_integer(location, name + "/nz", ctx);
  const std::vector<long long> p = read_integers(location, name + "/p", ctx);
  const std::vector<long long> index = read_integers(location, name + "/i", ctx);
  const std::vector<double> x = read_array<double>(location, name + "/x", H5T_NATIVE_DOUBLE, ctx);
  const std::string what = "FCLIB sparse matrix " + name;
  require(rows >= 0 && cols >= 0, ctx.where, what + " must have m, n >= 0 (file)", ctx.file);
  std::vector<Eigen::Triplet<double>> triplets;
  const auto add = [&](long long r, long long c, double v) {
    require(r >= 0 && r < rows && c >= 0 && c < cols, ctx.where, what + " has an entry outside m x n (file)", ctx.file);
    triplets.emplace_back(int(r), int(c), v);
  };
  if (nz == -1 || nz == -2) {
    // Compressed: p holds outer pointers (columns for -1, rows for -2), i the inner indices.
    const long long outer = nz == -1 ? cols : rows;
    require(p.size() >= std::size_t(outer + 1), ctx.where, what + " needs n + 1 (or m + 1) pointers in p (file)",
            ctx.file);
    const long long count = p[std::size_t(outer)];
    require(count >= 0 && index.size() >= std::size_t(count) && x.size() >= std::size_t(count), ctx.where,
            what + " has fewer i/x entries than p announces (file)", ctx.file);
    triplets.reserve(std::size_t(count));
    for (long long o = 0; o < outer; ++o) {
      require(p[std::size_t(o)] <= p[std::size_t(o + 1)] && p[std::size_t(o)] >= 0, ctx.where,
              what + " must have non-decreasing pointers p (file)", ctx.file);
      for (long long k = p[std::size_t(o)]; k < p[std::size_t(o + 1)]; ++k) {
        if (nz == -1)
          add(index[std::size_t(k)], o, x[std::size_t(k)]);
        else
          add(o, index[std::size_t(k)], x[std::size_t(k)]);
      }
    }
  } else {
    // Triplets: i rows, p columns.
    require(nz >= 0 && p.size() >= std::size_t(nz) && index.size() >= std::size_t(nz) && x.size() >= std::size_t(nz),
            ctx.where, what + " has fewer triplets than nz (file)", ctx.file);
    triplets.reserve(std::size_t(nz));
    for (long long k = 0; k < nz; ++k) add(index[std::size_t(k)], p[std::size_t(k)], x[std::size_t(k)]);
  }
  Eigen::SparseMatrix<double> a(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  a.setFromTriplets(triplets.begin(), triplets.end());  // duplicates are summed
  for (const double v : x) require(std::isfinite(v), ctx.where, what + " must be finite (file)", ctx.file);
  return a;
}

[[nodiscard]] inline fclib_solution read_solution(hid_t location, const std::string& name, const hdf5_context& ctx) {
  fclib_solution s;
  if (exists(location, name + "/v")) s.global_velocity = read_vector(location, name + "/v", ctx);
  if (exists(location, name + "/u")) s.local_velocity = read_vector(location, name + "/u", ctx);
  if (exists(location, name + "/r")) s.reaction = read_vector(location, name + "/r", ctx);
  return s;
}

[[nodiscard]] inline hdf5_handle create_group(hid_t location, const std::string& name, const hdf5_context& ctx) {
  hdf5_handle g(H5Gcreate2(location, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  require(g.valid(), ctx.where, "cannot create HDF5 group " + name + " (file)", ctx.file);
  return g;
}

/// A 1-D dataset of `count` elements of memory type `type` (stored as `file_type`).
inline void write_array(hid_t location, const std::string& name, hid_t file_type, hid_t type, const void* data,
                        std::size_t count, const hdf5_context& ctx) {
  const hsize_t dims[1] = {hsize_t(count)};
  const hdf5_handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  const hdf5_handle d(H5Dcreate2(location, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      H5Dclose);
  require(d.valid() && (count == 0 || H5Dwrite(d.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0), ctx.where,
          "cannot write HDF5 dataset " + name + " (file)", ctx.file);
}

/// Integers are stored as 32-bit little-endian, as fclib.c does.
inline void write_integers(hid_t location, const std::string& name, const std::vector<int>& values,
                           const hdf5_context& ctx) {
  write_array(location, name, H5T_STD_I32LE, H5T_NATIVE_INT, values.data(), values.size(), ctx);
}

inline void write_vector(hid_t location, const std::string& name, const Eigen::VectorXd& v, const hdf5_context& ctx) {
  write_array(location, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), std::size_t(v.size()), ctx);
}

/// A scalar fixed-length, NUL-terminated string (H5LTmake_dataset_string's layout).
inline void write_string(hid_t location, const std::string& name, const std::string& text, const hdf5_context& ctx) {
  const hdf5_handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), text.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  const hdf5_handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const hdf5_handle d(H5Dcreate2(location, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      H5Dclose);
  require(d.valid() && H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str()) >= 0, ctx.where,
          "cannot write HDF5 string " + name + " (file)", ctx.file);
}

/// The storage layouts of an FCLIB sparse matrix.
enum class sparse_layout { compressed_column, compressed_row, triplet };

/// Writes `a` as an FCLIB sparse matrix group (explicit zeros of `a` are kept).
inline void write_sparse(hid_t location, const std::string& name, const Eigen::SparseMatrix<double>& a,
                         sparse_layout layout, const hdf5_context& ctx) {
  const hdf5_handle g = create_group(location, name, ctx);
  std::vector<int> p, index;
  std::vector<double> x;
  int nz = -1;
  if (layout == sparse_layout::triplet) {
    for (Eigen::Index k = 0; k < a.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(a, k); it; ++it) {
        index.push_back(int(it.row()));
        p.push_back(int(it.col()));
        x.push_back(it.value());
      }
    nz = int(x.size());
  } else {
    Eigen::SparseMatrix<double> col_major = a;
    col_major.makeCompressed();
    Eigen::SparseMatrix<double, Eigen::RowMajor> row_major;
    if (layout == sparse_layout::compressed_row) {
      row_major = a;
      row_major.makeCompressed();
    }
    const bool by_row = layout == sparse_layout::compressed_row;
    const Eigen::Index outer = by_row ? row_major.outerSize() : col_major.outerSize();
    const int* outer_ptr = by_row ? row_major.outerIndexPtr() : col_major.outerIndexPtr();
    const int* inner_ptr = by_row ? row_major.innerIndexPtr() : col_major.innerIndexPtr();
    const double* value_ptr = by_row ? row_major.valuePtr() : col_major.valuePtr();
    p.assign(outer_ptr, outer_ptr + outer + 1);
    index.assign(inner_ptr, inner_ptr + p.back());
    x.assign(value_ptr, value_ptr + p.back());
    nz = by_row ? -2 : -1;
  }
  write_integers(g.get(), "m", {int(a.rows())}, ctx);
  write_integers(g.get(), "n", {int(a.cols())}, ctx);
  write_integers(g.get(), "nz", {nz}, ctx);
  write_integers(g.get(), "nzmax", {int(x.size())}, ctx);
  write_integers(g.get(), "p", p, ctx);
  write_integers(g.get(), "i", index, ctx);
  write_array(g.get(), "x", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, x.data(), x.size(), ctx);
}

inline void write_solution(hid_t location, const std::string& name, const fclib_solution& s, const hdf5_context& ctx) {
  const hdf5_handle g = create_group(location, name, ctx);
  if (s.global_velocity.size() > 0) write_vector(g.get(), "v", s.global_velocity, ctx);
  if (s.local_velocity.size() > 0) write_vector(g.get(), "u", s.local_velocity, ctx);
  if (s.reaction.size() > 0) write_vector(g.get(), "r", s.reaction, ctx);
}

/// W = Hᵀ M⁻¹ H and q = Hᵀ M⁻¹ f + w, with M checked symmetric (to 1e-12 relative) and
/// positive definite (all LDLᵀ pivots > 0).
[[nodiscard]] inline contact::local_problem condense(const fclib_global_data& g, const Eigen::VectorXd& friction,
                                                     const hdf5_context& ctx) {
  const Eigen::SparseMatrix<double> asymmetry = g.mass - Eigen::SparseMatrix<double>(g.mass.transpose());
  require(asymmetry.norm() <= 1e-12 * g.mass.norm(), ctx.where, "FCLIB global M must be symmetric (file)", ctx.file);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(g.mass);
  require(ldlt.info() == Eigen::Success && ldlt.vectorD().size() == g.mass.rows() &&
              (ldlt.vectorD().array() > 0).all(),
          ctx.where, "FCLIB global M must be positive definite (file)", ctx.file);
  const Eigen::SparseMatrix<double> minv_h = ldlt.solve(g.constraint);
  const Eigen::SparseMatrix<double> w = Eigen::SparseMatrix<double>(g.constraint.transpose()) * minv_h;
  const Eigen::VectorXd minv_f = ldlt.solve(g.momentum);
  contact::local_problem p;
  p.delassus = contact::block_sparse_matrix::from_sparse(w);
  p.free_velocity = g.constraint.transpose() * minv_f + g.offset;
  p.friction = friction;
  return p;
}

}  // namespace detail

/// Reads an FCLIB file (local or global formulation, 3-D only). A global problem is
/// condensed to the local one (W = Hᵀ M⁻¹ H, q = Hᵀ M⁻¹ f + w) and kept in `global`.
/// Throws moreau::error on a missing or malformed file, inconsistent sizes, a non-SPD M,
/// spacedim ≠ 3, negative friction or a W_αα with W_nn ≤ 0.
[[nodiscard]] inline fclib_problem read_fclib(const std::filesystem::path& path) {
  detail::hdf5_context ctx{"moreau::io::read_fclib", path.string()};
  const detail::hdf5_quiet quiet;
  require(std::filesystem::exists(path), ctx.where, "FCLIB file not found", ctx.file);
  ctx.file_bytes = std::max<std::uintmax_t>(1, std::filesystem::file_size(path));
  const detail::hdf5_handle file(H5Fopen(path.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  require(file.valid(), ctx.where, "not an HDF5 file", ctx.file);
  const hid_t f = file.get();

  fclib_problem out;
  std::string root;
  if (detail::exists(f, "fclib_local")) {
    out.formulation = fclib_formulation::local;
    root = "fclib_local/";
  } else if (detail::exists(f, "fclib_global")) {
    out.formulation = fclib_formulation::global;
    root = "fclib_global/";
  } else {
    require(false, ctx.where, "HDF5 file has neither /fclib_local nor /fclib_global", ctx.file);
  }
  out.space_dimension = int(detail::read_integer(f, root + "spacedim", ctx));
  require(out.space_dimension == 3, ctx.where, "only 3-D FCLIB problems are supported (spacedim)", out.space_dimension);
  const Eigen::VectorXd friction = detail::read_vector(f, root + "vectors/mu", ctx);
  const Eigen::Index n3 = 3 * friction.size();
  if (out.formulation == fclib_formulation::local) {
    const Eigen::SparseMatrix<double> w = detail::read_sparse(f, root + "W", ctx);
    require(w.rows() == n3 && w.cols() == n3, ctx.where, "FCLIB local W must be 3n x 3n for n = size of mu (rows)",
            w.rows());
    out.problem.delassus = contact::block_sparse_matrix::from_sparse(w);
    out.problem.free_velocity = detail::read_vector(f, root + "vectors/q", ctx);
    out.problem.friction = friction;
  } else {
    fclib_global_data g;
    g.mass = detail::read_sparse(f, root + "M", ctx);
    g.constraint = detail::read_sparse(f, root + "H", ctx);
    g.momentum = detail::read_vector(f, root + "vectors/f", ctx);
    g.offset = detail::read_vector(f, root + "vectors/w", ctx);
    require(g.mass.rows() == g.mass.cols(), ctx.where, "FCLIB global M must be square (columns)", g.mass.cols());
    require(g.constraint.rows() == g.mass.rows() && g.constraint.cols() == n3, ctx.where,
            "FCLIB global H must be (rows of M) x 3n (columns)", g.constraint.cols());
    require(g.momentum.size() == g.mass.rows(), ctx.where, "FCLIB global f must have one entry per row of M (size)",
            g.momentum.size());
    require(g.offset.size() == n3, ctx.where, "FCLIB global w must have 3 entries per contact (size)", g.offset.size());
    out.problem = detail::condense(g, friction, ctx);
    out.global = std::move(g);
  }
  contact::validate(out.problem, ctx.where);

  if (detail::exists(f, root + "info")) {
    fclib_info info;
    if (detail::exists(f, root + "info/title")) info.title = detail::read_string(f, root + "info/title", ctx);
    if (detail::exists(f, root + "info/description"))
      info.description = detail::read_string(f, root + "info/description", ctx);
    if (detail::exists(f, root + "info/math_info")) info.math_info = detail::read_string(f, root + "info/math_info", ctx);
    out.info = std::move(info);
  }
  if (detail::exists(f, "solution")) out.solution = detail::read_solution(f, "solution", ctx);
  if (detail::exists(f, "guesses/number_of_guesses")) {
    const long long count = detail::read_integer(f, "guesses/number_of_guesses", ctx);
    for (long long k = 1; k <= count; ++k) out.guesses.push_back(detail::read_solution(f, "guesses/" + std::to_string(k), ctx));
  }
  return out;
}

/// Writes the local formulation of `data` (W in compressed columns, q, μ, spacedim = 3) and
/// its info, solution and guesses when present, replacing `path`. The global data, if any,
/// is not written. Throws moreau::error when the file cannot be written.
inline void write_fclib_local(const std::filesystem::path& path, const fclib_problem& data) {
  const detail::hdf5_context ctx{"moreau::io::write_fclib_local", path.string()};
  contact::validate(data.problem, ctx.where);
  const detail::hdf5_quiet quiet;
  const detail::hdf5_handle file(H5Fcreate(path.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  require(file.valid(), ctx.where, "cannot create the HDF5 file", ctx.file);
  const detail::hdf5_handle local = detail::create_group(file.get(), "fclib_local", ctx);
  detail::write_sparse(local.get(), "W", data.problem.delassus.to_sparse(), detail::sparse_layout::compressed_column, ctx);
  {
    const detail::hdf5_handle vectors = detail::create_group(local.get(), "vectors", ctx);
    detail::write_vector(vectors.get(), "q", data.problem.free_velocity, ctx);
    detail::write_vector(vectors.get(), "mu", data.problem.friction, ctx);
  }
  detail::write_integers(local.get(), "spacedim", {3}, ctx);
  if (data.info) {
    const detail::hdf5_handle info = detail::create_group(local.get(), "info", ctx);
    detail::write_string(info.get(), "title", data.info->title, ctx);
    detail::write_string(info.get(), "description", data.info->description, ctx);
    detail::write_string(info.get(), "math_info", data.info->math_info, ctx);
  }
  if (data.solution) detail::write_solution(file.get(), "solution", *data.solution, ctx);
  if (!data.guesses.empty()) {
    const detail::hdf5_handle guesses = detail::create_group(file.get(), "guesses", ctx);
    detail::write_integers(guesses.get(), "number_of_guesses", {int(data.guesses.size())}, ctx);
    for (std::size_t k = 0; k < data.guesses.size(); ++k)
      detail::write_solution(guesses.get(), std::to_string(k + 1), data.guesses[k], ctx);
  }
  require(H5Fflush(file.get(), H5F_SCOPE_GLOBAL) >= 0, ctx.where, "cannot flush the HDF5 file", ctx.file);
}

/// Writes one local problem (e.g. a step's, for the FCLIB tools) with an optional info group.
inline void write_fclib_local(const std::filesystem::path& path, const contact::local_problem& problem,
                              std::optional<fclib_info> info = std::nullopt) {
  fclib_problem data;
  data.problem = problem;
  data.info = std::move(info);
  write_fclib_local(path, data);
}

}  // namespace moreau::io

#else  // !MOREAU_HAS_HDF5

namespace moreau::io {

/// False: built without HDF5 (link moreau::hdf5 to read and write FCLIB files).
inline constexpr bool fclib_available = false;

}  // namespace moreau::io

#endif  // MOREAU_HAS_HDF5

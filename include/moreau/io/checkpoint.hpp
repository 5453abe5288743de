// SPDX-License-Identifier: MIT
// Checkpoint and restart of a world, bit for bit: a run of N steps equals k steps, a checkpoint,
// a restart in a new process and N − k steps (tests/restart/). What a checkpoint holds is every
// number the next step reads: the body arrays (states, masses and inertias, materials, ids,
// shape data), the material table and its pair parameters, the persistent contact set (impulses,
// tangent frames, anchors, its layout), the time, step count, last Δt and next id, and an
// explicit integrator's forces and energy reference. The shuffle of the contacts is drawn from
// the solver seed and the step count, so it needs no state of its own; nor does the broad
// phase: a cell grid is rebuilt every step, and a Verlet list lists its pairs in (i, j) order,
// so the list a restart builds afresh gives the same contacts in the same order.
//
// Restart is LMGC90's: the program builds the scene again as it built it (the same definition,
// materials, walls and bodies in the same order), then read_checkpoint() drops the bodies the
// run had removed (by id), checks that the shapes are the checkpoint's, and overwrites the
// state. The walls and the definition are the program's; the shapes must match exactly.
//
// Format, version 1 (the project's own; HDF5 is not needed): "MOREAUCK", u32 version, u32
// 0x01020304 written in the machine's byte order (a reader of the other order stops), u32
// sizeof(scalar), the Config's policy signature (u32 length + bytes: the type names of its
// scalar, shapes, kinematics, law, solver, integrator, drag and broad phase as this compiler
// names them), u64 payload length, the payload, u64 FNV-1a of the payload. The payload is a
// sequence of arrays, each u64 count, u32 element size, the elements' bytes, in a fixed order;
// the last holds the program's own data (write_checkpoint's `extra`: the jet's sensor history).
// A file of another Config, a truncated or altered file: moreau::error naming the file and what
// is wrong, before the world is touched.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <unordered_set>
#include <utility>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/io/state_hash.hpp>

namespace moreau::io {

/// Format version written by write_checkpoint and the only one read_checkpoint reads.
inline constexpr std::uint32_t checkpoint_version = 1;

/// The policies of `Config`, as this compiler names their types.
template <class Config> [[nodiscard]] std::string config_signature() {
  std::string s;
  for (const char* name :
       {typeid(typename Config::scalar).name(), typeid(typename Config::shapes).name(),
        typeid(typename Config::kinematics).name(), typeid(typename Config::contact_law).name(),
        typeid(typename Config::solver).name(), typeid(typename Config::integrator).name(),
        typeid(typename Config::drag).name(), typeid(typename Config::broad_phase).name()}) {
    s += name;
    s += ';';
  }
  return s;
}

namespace detail {

// Written and read as its bytes: a value that owns nothing (Eigen's fixed-size matrices and
// quaternions are not trivially copyable by the trait's letter, but hold only their coefficients).
template <class T>
concept plain_bytes = std::is_trivially_destructible_v<T> && !std::is_pointer_v<T>;

}  // namespace detail

/// The payload as it is written: arrays of plain values (a program adds its own data with it,
/// see write_checkpoint's `extra`).
class checkpoint_writer {
 public:
  template <class T> void value(const T& v) { array(std::span<const T>(&v, 1)); }
  template <detail::plain_bytes T> void array(std::span<const T> a) {
    put(std::uint64_t(a.size()));
    put(std::uint32_t(sizeof(T)));
    bytes_.append(reinterpret_cast<const char*>(a.data()), a.size_bytes());
  }
  template <class T> void array(const std::vector<T>& v) { array(std::span<const T>(v)); }
  [[nodiscard]] const std::string& bytes() const noexcept { return bytes_; }

 private:
  template <class T> void put(const T& v) { bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T)); }
  std::string bytes_;
};

/// The payload as it is read back: each array's count and element size are checked, and a
/// mismatch throws moreau::error naming the file and the array.
class checkpoint_reader {
 public:
  checkpoint_reader(std::string_view bytes, std::string path) : bytes_(bytes), path_(std::move(path)) {}
  template <class T> void value(const char* what, T& v) {
    std::vector<T> a;
    array(what, a);
    if (a.size() != 1) fail(std::string(what) + ": one value expected", a.size());
    v = a.front();
  }
  template <detail::plain_bytes T> void array(const char* what, std::vector<T>& out) {
    std::uint64_t count = 0;
    std::uint32_t size = 0;
    get(what, count);
    get(what, size);
    if (size != sizeof(T)) fail(std::string(what) + ": element size differs from this build's", size);
    if (count > (bytes_.size() - at_) / sizeof(T)) fail(std::string(what) + ": more elements than the file holds", count);
    out.resize(count);
    if (count > 0) std::memcpy(static_cast<void*>(out.data()), bytes_.data() + at_, count * sizeof(T));
    at_ += count * sizeof(T);
  }
  void finish() const {
    if (at_ != bytes_.size()) fail("bytes left after the last array", bytes_.size() - at_);
  }
  template <class V> [[noreturn]] void fail(const std::string& what, const V& value) const {
    throw error("moreau::io::read_checkpoint", "'" + path_ + "': " + what, moreau::detail::to_text(value));
  }

 private:
  template <class T> void get(const char* what, T& v) {
    if (bytes_.size() - at_ < sizeof(T)) fail(std::string(what) + ": the payload ends inside it", at_);
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
  }
  std::string_view bytes_;
  std::string path_;
  std::size_t at_ = 0;
};

namespace detail {
constexpr char checkpoint_magic[8] = {'M', 'O', 'R', 'E', 'A', 'U', 'C', 'K'};
constexpr std::uint32_t byte_order_mark = 0x01020304u;

}  // namespace detail

/// Reads and writes the parts of a world (and of its contact set and material table) that a
/// checkpoint holds, in one fixed order.
struct checkpoint_access {
  template <class World, class Archive, class Store> static void store_arrays(Archive&& f, Store& b) {
    // Every array of the body store, by name, in declaration order.
    if constexpr (World::has_polyhedra) {
      f("position", b.position), f("orientation", b.orientation), f("velocity", b.velocity),
          f("angular_velocity", b.angular_velocity), f("inverse_mass", b.inverse_mass),
          f("principal_inertia", b.principal_inertia), f("material", b.material), f("id", b.id),
          f("shape_type", b.shape_type), f("shape_index", b.shape_index), f("bounding_radius", b.bounding_radius),
          f("inscribed_radius", b.inscribed_radius);
    } else {
      f("shape", b.shape), f("position", b.position), f("velocity", b.velocity);
      if constexpr (World::has_rotation)
        f("orientation", b.orientation), f("angular_velocity", b.angular_velocity),
            f("inverse_inertia", b.inverse_inertia);
      f("inverse_mass", b.inverse_mass), f("material", b.material), f("id", b.id);
    }
  }

  template <class World> static std::string payload(const World& w, std::string_view extra) {
    checkpoint_writer out;
    store_arrays<World>([&](const char*, const auto& a) { out.array(a); }, w.bodies_);
    out.value(std::uint64_t(w.materials_.materials_.size()));
    out.array(w.materials_.materials_);
    out.array(w.materials_.pairs_);
    out.value(w.materials_.defaults_);
    out.array(w.memory_.entries_);
    out.array(w.memory_.start_);
    out.value(std::uint8_t(w.memory_.by_body_));
    out.value(w.time_);
    out.value(w.step_count_);
    out.value(w.last_dt_);
    out.value(w.next_id_);
    out.array(w.force_);
    out.array(w.torque_);
    out.value(std::uint8_t(w.forces_valid_));
    out.value(w.energy_reference_);
    out.value(std::uint8_t(w.energy_reference_set_));
    out.array(std::span<const char>(extra.data(), extra.size()));
    return out.bytes();
  }

  template <class World>
  static std::string restore(World& w, std::string_view bytes, const std::string& path) {
    checkpoint_reader in(bytes, path);
    typename World::store_type saved;
    store_arrays<World>([&](const char* what, auto& a) { in.array(what, a); }, saved);
    const std::size_t n = saved.id.size();
    bool sizes_agree = true;
    store_arrays<World>([&](const char*, const auto& a) { sizes_agree = sizes_agree && a.size() == n; }, saved);
    if (!sizes_agree) in.fail("the body arrays differ in length", n);
    decltype(w.materials_.materials_) materials;
    decltype(w.materials_.pairs_) pairs;
    std::uint64_t material_count = 0;
    typename decltype(w.materials_)::pair_parameters defaults{};
    in.value("material count", material_count);
    in.array("materials", materials);
    in.array("pair parameters", pairs);
    in.value("default pair parameters", defaults);
    if (materials.size() != material_count || pairs.size() != material_count * material_count)
      in.fail("the material table is inconsistent", material_count);
    decltype(w.memory_.entries_) entries;
    decltype(w.memory_.start_) start;
    std::uint8_t by_body = 0, forces_valid = 0, energy_set = 0;
    in.array("contact entries", entries);
    in.array("contact layout", start);
    in.value("contact layout kind", by_body);
    double time = 0;
    std::uint64_t step_count = 0, next_id = 0;
    typename World::scalar last_dt = 0;
    in.value("time", time);
    in.value("step count", step_count);
    in.value("last dt", last_dt);
    in.value("next id", next_id);
    decltype(w.force_) force, torque;
    double energy_reference = 0;
    in.array("forces", force);
    in.array("torques", torque);
    in.value("forces valid", forces_valid);
    in.value("energy reference", energy_reference);
    in.value("energy reference set", energy_set);
    std::vector<char> extra;
    in.array("program data", extra);
    in.finish();
    for (const auto& e : entries)
      if (e.partner != std::remove_cvref_t<decltype(w.memory_)>::empty &&
          (e.a >= n || (!(e.partner & World::wall_bit) && e.partner >= n)))
        in.fail("a contact refers to no body of the checkpoint", e.a);
    if (by_body && start.size() < n + 1) in.fail("the contact layout is shorter than the bodies", start.size());

    // The world built again: the bodies the run had removed are dropped, after every check.
    if (w.materials_.size() != material_count)
      in.fail("the world has " + std::to_string(w.materials_.size()) + " materials, the checkpoint",
              material_count);
    auto& b = w.bodies_;
    const std::unordered_set<std::uint64_t> kept(saved.id.begin(), saved.id.end());
    std::vector<std::size_t> slots;  // the world's slot of each checkpoint body
    for (std::size_t slot = 0; slot < b.size(); ++slot)
      if (kept.count(b.id[slot]) != 0) slots.push_back(slot);
    if (slots.size() != n)
      in.fail("the world holds " + std::to_string(slots.size()) + " of the checkpoint's bodies, the checkpoint", n);
    const auto same = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t s = slots[k];
      if (b.id[s] != saved.id[k]) in.fail("the world holds the checkpoint's bodies in another order (body id)", b.id[s]);
      bool shape_agrees;
      if constexpr (World::has_polyhedra)
        shape_agrees = same(b.shape_type[s], saved.shape_type[k]) && same(b.shape_index[s], saved.shape_index[k]) &&
                       same(b.bounding_radius[s], saved.bounding_radius[k]) &&
                       same(b.inscribed_radius[s], saved.inscribed_radius[k]);
      else
        shape_agrees = same(b.shape[s], saved.shape[k]);
      if (!shape_agrees) in.fail("the shape of body id " + std::to_string(b.id[s]) + " is not the checkpoint's", s);
    }
    w.remove_bodies_if_not([&](std::size_t slot) { return kept.count(b.id[slot]) != 0; });
    b = std::move(saved);
    w.materials_.materials_ = std::move(materials);
    w.materials_.pairs_ = std::move(pairs);
    w.materials_.defaults_ = defaults;
    w.memory_.entries_ = std::move(entries);
    w.memory_.start_ = std::move(start);
    w.memory_.sorted_.clear();
    w.memory_.by_body_ = by_body != 0;
    w.records_.clear();
    w.info_.clear();
    w.time_ = time;
    w.step_count_ = step_count;
    w.last_dt_ = last_dt;
    w.next_id_ = next_id;
    w.force_ = std::move(force);
    w.torque_ = std::move(torque);
    w.forces_valid_ = forces_valid != 0;
    w.energy_reference_ = energy_reference;
    w.energy_reference_set_ = energy_set != 0;
    return std::string(extra.begin(), extra.end());
  }
};

/// Writes the state of `w` to `path`, replaced as a whole (written beside it, then renamed), with
/// `extra`, the program's own data (e.g. a sensor's history), checksummed with the rest.
/// O(N + contacts).
template <class World> void write_checkpoint(const World& w, const std::string& path, std::string_view extra = {}) {
  const std::string payload = checkpoint_access::payload(w, extra);
  const std::string signature = config_signature<typename World::config>();
  fnv1a h;
  h.add_bytes(payload.data(), payload.size());
  const std::string partial = path + ".partial";  // a run killed while writing leaves the last file whole
  std::ofstream out(partial, std::ios::binary | std::ios::trunc);
  require(bool(out), "moreau::io::write_checkpoint", "cannot open the file for writing", partial);
  const auto put = [&](const auto& v) { out.write(reinterpret_cast<const char*>(&v), sizeof(v)); };
  out.write(detail::checkpoint_magic, sizeof detail::checkpoint_magic);
  put(checkpoint_version);
  put(detail::byte_order_mark);
  put(std::uint32_t(sizeof(typename World::scalar)));
  put(std::uint32_t(signature.size()));
  out.write(signature.data(), std::streamsize(signature.size()));
  put(std::uint64_t(payload.size()));
  out.write(payload.data(), std::streamsize(payload.size()));
  put(h.value());
  out.close();
  require(bool(out), "moreau::io::write_checkpoint", "writing the file failed", partial);
  require(std::rename(partial.c_str(), path.c_str()) == 0, "moreau::io::write_checkpoint",
          "cannot rename the written file to", path);
}

/// Restores the state written by write_checkpoint into `w`, a world of the same Config built
/// again as the run built it (see the top of this file). Throws moreau::error, naming the file
/// and what is wrong, before changing `w` when the file is not a checkpoint of this Config
/// (truncated, altered, another version, byte order, scalar or Config). Returns the program data
/// that write_checkpoint was given.
template <class World> std::string read_checkpoint(World& w, const std::string& path) {
  constexpr std::string_view where = "moreau::io::read_checkpoint";
  std::ifstream in(path, std::ios::binary);
  require(bool(in), where, "cannot open the file", path);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t at = 0;
  const auto fail = [&](const std::string& what, const auto& value) {
    throw error(where, "'" + path + "': " + what, moreau::detail::to_text(value));
  };
  const auto get = [&](auto& v, const char* what) {
    if (file.size() - at < sizeof(v)) fail(std::string("the file ends inside the ") + what, file.size());
    std::memcpy(&v, file.data() + at, sizeof(v));
    at += sizeof(v);
  };
  char magic[8];
  get(magic, "header");
  if (std::memcmp(magic, detail::checkpoint_magic, sizeof magic) != 0) fail("not a moreau checkpoint", file.size());
  std::uint32_t version = 0, order = 0, scalar_size = 0, signature_size = 0;
  get(version, "header");
  if (version != checkpoint_version)
    fail("format version " + std::to_string(version) + " is not the one this build reads", checkpoint_version);
  get(order, "header");
  if (order != detail::byte_order_mark) fail("written on a machine of the other byte order", order);
  get(scalar_size, "header");
  if (scalar_size != sizeof(typename World::scalar)) fail("written with another scalar type (bytes)", scalar_size);
  get(signature_size, "header");
  if (file.size() - at < signature_size) fail("the file ends inside the Config signature", file.size());
  const std::string signature = file.substr(at, signature_size);
  at += signature_size;
  if (signature != config_signature<typename World::config>())
    fail("written by another Config (policies " + signature + "), not this world's", config_signature<typename World::config>());
  std::uint64_t payload_size = 0, checksum = 0;
  get(payload_size, "header");
  if (file.size() - at < payload_size + sizeof checksum)
    fail("truncated: the payload and checksum need " + std::to_string(payload_size + sizeof checksum) + " bytes, the file has",
         file.size() - at);
  const std::string_view payload(file.data() + at, payload_size);
  at += payload_size;
  get(checksum, "checksum");
  if (at != file.size()) fail("bytes after the checksum", file.size() - at);
  fnv1a h;
  h.add_bytes(payload.data(), payload.size());
  if (h.value() != checksum) fail("the checksum does not match: the file was altered or damaged", checksum);
  return checkpoint_access::restore(w, payload, path);
}

}  // namespace moreau::io

#include "formats/response_artifact.hpp"

#include <map>
#include <tuple>

#include "core/error.hpp"

namespace gsr::response {

namespace {

template <class T, class F>
std::vector<T> per_load(const std::vector<OverloadResult>& loads, F f) {
  std::vector<T> v;
  v.reserve(loads.size());
  for (const OverloadResult& r : loads) v.push_back(static_cast<T>(f(r)));
  return v;
}

// One audit field of every result, as the dataset's type.
template <class T, class M>
std::vector<T> audit_field(const std::vector<OverloadResult>& results, M Audit::*field) {
  return per_load<T>(results, [field](const OverloadResult& r) { return r.audit.*field; });
}

// Contact forces of the figure-7 load point before and after, matched by pair (i, j): a contact
// present on one side only has zero force on the other.
void write_contact_changes(artifact::ArtifactWriter& out, const Reference& ref, const OverloadResult& r) {
  struct Entry {
    double shift = 0.0, fn0 = 0.0, ft0 = 0.0, fn1 = 0.0, ft1 = 0.0;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, Entry> by_pair;
  const auto& reference = ref.network->contacts();
  for (std::size_t k = 0; k < reference.size(); ++k) {
    Entry& e = by_pair[{reference[k].i, reference[k].j}];
    e.shift = reference[k].shift;
    e.fn0 = ref.contact_fn[k];
    e.ft0 = ref.contact_ft[k];
  }
  for (std::size_t k = 0; k < r.contacts.size(); ++k) {
    Entry& e = by_pair[{r.contacts[k].i, r.contacts[k].j}];
    e.shift = r.contacts[k].shift;
    e.fn1 = r.contact_fn[k];
    e.ft1 = r.contact_ft[k];
  }
  const auto& x = ref.snapshot.x[0];
  const auto& y = ref.snapshot.y[0];
  const double w = ref.snapshot.width;
  std::vector<std::uint64_t> i, j;
  std::vector<double> xi, yi, xj, yj, fn0, ft0, fn1, ft1;
  for (const auto& [key, e] : by_pair) {
    i.push_back(key.first);
    j.push_back(key.second);
    // Drawn with disc i's centre in [0, W) and j at the image the contact uses.
    const double wrap = w * std::floor(x[key.first] / w);
    xi.push_back(x[key.first] - wrap);
    yi.push_back(y[key.first]);
    xj.push_back(x[key.second] + e.shift - wrap);
    yj.push_back(y[key.second]);
    fn0.push_back(e.fn0);
    ft0.push_back(e.ft0);
    fn1.push_back(e.fn1);
    ft1.push_back(e.ft1);
  }
  out.write("figure7/i", i, "1", "first disc of the contact");
  out.write("figure7/j", j, "1", "second disc of the contact");
  out.write("figure7/x_i", xi, "length", "centre of disc i, wrapped into [0, W)");
  out.write("figure7/y_i", yi, "length", "centre of disc i");
  out.write("figure7/x_j", xj, "length", "centre of disc j at the image of the contact (may lie outside [0, W))");
  out.write("figure7/y_j", yj, "length", "centre of disc j");
  out.write("figure7/f_n_before", fn0, "force", "normal force before the overload (0: no contact)");
  out.write("figure7/f_t_before", ft0, "force", "tangential force before (along t = (-n_y, n_x), n from i to j)");
  out.write("figure7/f_n_after", fn1, "force", "normal force after the overload of the figure-7 load point");
  out.write("figure7/f_t_after", ft1, "force", "tangential force after");
}

}  // namespace

void write_response(artifact::ArtifactWriter& out, const Reference& ref, const std::vector<OverloadResult>& loads,
                    const OverloadResult& half, const LinearityCheck& linearity) {
  const std::size_t nb = ref.bottom.size(), nl = loads.size();
  const double w = ref.snapshot.width;

  std::vector<std::uint64_t> bottom(ref.bottom.begin(), ref.bottom.end());
  std::vector<double> bx, by;
  for (std::uint32_t i : ref.bottom) {
    bx.push_back(ref.snapshot.x[0][i] - w * std::floor(ref.snapshot.x[0][i] / w));
    by.push_back(ref.snapshot.y[0][i]);
  }
  out.write("bottom/disc", bottom, "1", "index of each bottom (fixed) grain");
  out.write("bottom/x", bx, "length", "centre of each bottom grain, in [0, W)");
  out.write("bottom/y", by, "length", "centre height of each bottom grain");
  out.write("bottom/before_fx", ref.bottom_fx, "force", "x force the grains exert on each bottom grain before the overloads");
  out.write("bottom/before_fy", ref.bottom_fy, "force", "y force on each bottom grain before (negative: pushed down)");

  out.write("load_points/disc", per_load<std::uint64_t>(loads, [](auto& r) { return r.point.disc; }), "1", "loaded grain");
  out.write("load_points/x", per_load<double>(loads, [](auto& r) { return r.point.x; }), "length", "centre of the loaded grain, in [0, W)");
  out.write("load_points/y", per_load<double>(loads, [](auto& r) { return r.point.y; }), "length", "centre height of the loaded grain");
  out.write("load_points/force_x", per_load<double>(loads, [](auto& r) { return r.force_x; }), "force", "applied F0, x");
  out.write("load_points/force_y", per_load<double>(loads, [](auto& r) { return r.force_y; }), "force", "applied F0, y");
  out.write("load_points/linear", per_load<std::uint8_t>(loads, [](auto& r) { return r.audit.linear(); }), "1",
            "1: stayed in the linear regime (used downstream); 0: excluded");
  out.write("load_points/contacts_made", audit_field<std::uint64_t>(loads, &Audit::contacts_made), "1", "contacts made during ramp and relaxation");
  out.write("load_points/contacts_broken", audit_field<std::uint64_t>(loads, &Audit::contacts_broken), "1", "contacts broken during ramp and relaxation");
  out.write("load_points/network_gained", audit_field<std::uint64_t>(loads, &Audit::network_gained), "1", "contacts of the final network not in the reference one");
  out.write("load_points/network_lost", audit_field<std::uint64_t>(loads, &Audit::network_lost), "1", "contacts of the reference network not in the final one");
  out.write("load_points/largest_changed_force", audit_field<double>(loads, &Audit::largest_changed_force), "force", "largest normal force of a gained (after) or lost (before) contact");
  out.write("load_points/sliding_contacts", audit_field<std::uint64_t>(loads, &Audit::sliding_contacts), "1", "distinct contacts that slid at some step");
  out.write("load_points/sliding_contact_steps", audit_field<std::uint64_t>(loads, &Audit::sliding_contact_steps), "1", "sliding contacts summed over steps");
  out.write("load_points/ramp_steps", audit_field<std::uint64_t>(loads, &Audit::ramp_steps), "1", "steps of the linear ramp of F0");
  out.write("load_points/relaxation_steps", audit_field<std::uint64_t>(loads, &Audit::relaxation_steps), "1", "steps until the equilibrium tests held");
  out.write("load_points/polish_iterations", per_load<std::uint64_t>(loads, [](auto& r) { return r.audit.polish.iterations; }), "1", "Newton iterations of the static polish");
  out.write("load_points/polish_opened", per_load<std::uint64_t>(loads, [](auto& r) { return r.audit.polish.opened; }), "1", "network contacts open at the static state");
  out.write("load_points/polish_at_coulomb", per_load<std::uint64_t>(loads, [](auto& r) { return r.audit.polish.at_coulomb; }), "1", "network contacts at the Coulomb cap (sliding) at the static state");
  out.write("load_points/polish_new_overlaps", per_load<std::uint64_t>(loads, [](auto& r) { return r.audit.polish.new_overlaps; }), "1", "non-network pairs overlapping at the static state");
  out.write("load_points/polish_residual", per_load<double>(loads, [](auto& r) { return r.audit.polish.max_residual; }), "force", "largest out-of-balance force left on a grain");

  std::vector<double> after_fx, after_fy, dfx, dfy, offset, sum_fx, sum_fy;
  for (const OverloadResult& r : loads) {
    double sx = 0.0, sy = 0.0;
    for (std::size_t b = 0; b < nb; ++b) {
      after_fx.push_back(r.bottom_fx[b]);
      after_fy.push_back(r.bottom_fy[b]);
      dfx.push_back(r.bottom_fx[b] - ref.bottom_fx[b]);
      dfy.push_back(r.bottom_fy[b] - ref.bottom_fy[b]);
      offset.push_back(periodic_offset(bx[b], r.point.x, w));
      sx += dfx.back();
      sy += dfy.back();
    }
    sum_fx.push_back(sx);
    sum_fy.push_back(sy);
  }
  const std::vector<std::uint64_t> shape{nl, nb};
  out.write<double>("response/after_fx", after_fx, shape, "force", "[load point, bottom grain] x force after");
  out.write<double>("response/after_fy", after_fy, shape, "force", "[load point, bottom grain] y force after");
  out.write<double>("response/delta_fx", dfx, shape, "force", "[load point, bottom grain] after - before, x");
  out.write<double>("response/delta_fy", dfy, shape, "force", "[load point, bottom grain] after - before, y");
  out.write<double>("response/offset_x", offset, shape, "length", "[load point, bottom grain] x_bottom - x_load, nearest image, in [-W/2, W/2)");
  out.write("response/sum_delta_fx", sum_fx, "force", "summed change of the bottom x forces (sum rule: = F0_x)");
  out.write("response/sum_delta_fy", sum_fy, "force", "summed change of the bottom y forces (sum rule: = F0_y)");

  std::vector<double> hfx, hfy;
  for (std::size_t b = 0; b < nb; ++b) {
    hfx.push_back(half.bottom_fx[b] - ref.bottom_fx[b]);
    hfy.push_back(half.bottom_fy[b] - ref.bottom_fy[b]);
  }
  out.write("linearity/half_delta_fx", hfx, "force", "bottom x force change for F0/2 on the figure-7 load point");
  out.write("linearity/half_delta_fy", hfy, "force", "bottom y force change for F0/2 on the figure-7 load point");
  out.attribute("linearity_load_point", std::uint64_t{linearity.load_point});
  out.attribute("linearity_relative_difference", linearity.relative_difference);
  out.attribute("linearity_tolerance", linearity.tolerance);
  out.attribute("linearity_holds", std::int64_t{linearity.holds() ? 1 : 0});
  out.attribute("linearity_half_linear", std::int64_t{half.audit.linear() ? 1 : 0});

  write_contact_changes(out, ref, loads.at(linearity.load_point));
  out.attribute("figure7_load_point", std::uint64_t{linearity.load_point});

  std::uint64_t excluded = 0;
  for (const OverloadResult& r : loads) excluded += r.audit.linear() ? 0 : 1;
  out.attribute("load_point_count", std::uint64_t{nl});
  out.attribute("nonlinear_count", excluded);
  out.attribute("reference_polish_iterations", std::uint64_t(ref.polish.iterations));
  out.attribute("reference_polish_residual", ref.polish.max_residual);
  out.attribute("reference_at_coulomb", std::uint64_t(ref.polish.at_coulomb));
}

void write_dynamic_audit(artifact::ArtifactWriter& out, const std::vector<std::size_t>& audited,
                         const std::vector<double>& difference, const std::vector<OverloadResult>& dynamic) {
  std::vector<std::uint64_t> index(audited.begin(), audited.end());
  out.write("dynamic_audit/load_point", index, "1", "load point (index into load_points/) also run by the dynamic method");
  out.write("dynamic_audit/relative_difference", difference, "1",
            "|dynamic - static| / |static| over the bottom force changes (both components)");
  out.write("dynamic_audit/linear", per_load<std::uint8_t>(dynamic, [](auto& r) { return r.audit.linear(); }), "1",
            "1: the dynamic overload stayed in the linear regime (no contact made or broken, relaxed, polished)");
  out.write("dynamic_audit/contacts_made", audit_field<std::uint64_t>(dynamic, &Audit::contacts_made), "1", "contacts made during the dynamic ramp and relaxation");
  out.write("dynamic_audit/contacts_broken", audit_field<std::uint64_t>(dynamic, &Audit::contacts_broken), "1", "contacts broken during the dynamic ramp and relaxation");
  out.write("dynamic_audit/sliding_contacts", audit_field<std::uint64_t>(dynamic, &Audit::sliding_contacts), "1", "distinct contacts that slid at some step of the dynamic run");
  out.write("dynamic_audit/relaxation_steps", audit_field<std::uint64_t>(dynamic, &Audit::relaxation_steps), "1", "steps until the equilibrium tests held");
}

ResponseData read_response(const artifact::ArtifactReader& in) {
  ResponseData d;
  d.width = in.number("width");
  d.layer_thickness = in.number("layer_thickness");
  d.mean_diameter = in.number("mean_diameter");
  d.force = in.number("force");
  d.direction_deg = in.number("direction_deg");
  d.offset_x = in.doubles("response/offset_x");
  d.delta_fx = in.doubles("response/delta_fx");
  d.delta_fy = in.doubles("response/delta_fy");
  d.linear = in.uint8s("load_points/linear");
  d.load_disc = in.uint64s("load_points/disc");
  d.linearity_tolerance = in.number("linearity_tolerance");
  d.load_points = d.linear.size();
  d.bottom_grains = in.doubles("bottom/x").size();
  return d;  // every response/ dataset is load points x bottom grains: the schema checked it
}

ResponseAudit read_response_audit(const artifact::ArtifactReader& in) {
  ResponseAudit a;
  a.mean_grain_weight = in.number("mean_grain_weight");
  a.force = in.number("force");
  a.direction_deg = in.number("direction_deg");
  a.linearity_relative_difference = in.number("linearity_relative_difference");
  a.linearity_tolerance = in.number("linearity_tolerance");
  a.nonlinear_count = in.unsigned_integer("nonlinear_count");
  a.contacts_made = in.uint64s("load_points/contacts_made");
  a.contacts_broken = in.uint64s("load_points/contacts_broken");
  a.network_gained = in.uint64s("load_points/network_gained");
  a.network_lost = in.uint64s("load_points/network_lost");
  a.sliding_contacts = in.uint64s("load_points/sliding_contacts");
  a.ramp_steps = in.uint64s("load_points/ramp_steps");
  a.relaxation_steps = in.uint64s("load_points/relaxation_steps");
  a.polish_opened = in.uint64s("load_points/polish_opened");
  a.polish_at_coulomb = in.uint64s("load_points/polish_at_coulomb");
  a.polish_new_overlaps = in.uint64s("load_points/polish_new_overlaps");
  a.largest_changed_force = in.doubles("load_points/largest_changed_force");
  a.force_x = in.doubles("load_points/force_x");
  a.force_y = in.doubles("load_points/force_y");
  a.sum_delta_fx = in.doubles("response/sum_delta_fx");
  a.sum_delta_fy = in.doubles("response/sum_delta_fy");
  a.linear = in.uint8s("load_points/linear");
  if (in.has("dynamic_audit/load_point")) {
    const auto point = in.uint64s("dynamic_audit/load_point");
    const auto difference = in.doubles("dynamic_audit/relative_difference");
    const auto linear = in.uint8s("dynamic_audit/linear");
    const auto made = in.uint64s("dynamic_audit/contacts_made"), broken = in.uint64s("dynamic_audit/contacts_broken");
    const auto sliding = in.uint64s("dynamic_audit/sliding_contacts");
    for (std::size_t k = 0; k < point.size(); ++k)
      a.dynamic_audit.push_back({.load_point = point[k], .contacts_made = made[k], .contacts_broken = broken[k],
                                 .sliding_contacts = sliding[k], .relative_difference = difference[k],
                                 .linear = linear[k] != 0});
  }
  return a;
}

Figure7Data read_figure7(const artifact::ArtifactReader& in) {
  Figure7Data f;
  f.x_i = in.doubles("figure7/x_i");
  f.y_i = in.doubles("figure7/y_i");
  f.x_j = in.doubles("figure7/x_j");
  f.y_j = in.doubles("figure7/y_j");
  f.f_n_before = in.doubles("figure7/f_n_before");
  f.f_n_after = in.doubles("figure7/f_n_after");
  f.force = in.number("force");
  f.width = in.number("width");
  f.direction_deg = in.number("direction_deg");
  f.mean_diameter = in.number("mean_diameter");
  const auto point = in.unsigned_integer("figure7_load_point");  // below the load points: the schema
  f.load_x = in.doubles("load_points/x")[point];
  f.load_y = in.doubles("load_points/y")[point];
  return f;
}

}  // namespace gsr::response

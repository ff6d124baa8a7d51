#include "core/io/mjcf_contacts.hpp"

#include <map>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "core/error.hpp"
#include "core/io/model_file.hpp"

namespace whip {
namespace {

using tinyxml2::XMLElement;

class ContactParser {
 public:
  ContactParser(const std::string& source, const MjcfImport& import) : source_(source) {
    for (std::size_t i = 0; i < import.tree.hinges.size(); ++i) hinge_of_[import.tree.hinges[i].body] = static_cast<int>(i);
  }

  MjcfContacts run(const tinyxml2::XMLDocument& doc, const Model& model) {
    const XMLElement* root = doc.RootElement();
    for (const XMLElement* e = root->FirstChildElement("default"); e; e = e->NextSiblingElement("default"))
      default_geom_ = e->FirstChildElement("geom");
    for (const XMLElement* e = root->FirstChildElement("option"); e; e = e->NextSiblingElement("option")) option(e);
    for (const XMLElement* e = root->FirstChildElement("worldbody"); e; e = e->NextSiblingElement("worldbody"))
      children(e, -1, Vec3::Zero());
    for (const XMLElement* e = root->FirstChildElement("contact"); e; e = e->NextSiblingElement("contact")) contact(e);
    out_.contacts.filter_parent = filter_parent_of(model);
    out_.contacts.finalize(model);
    out_.has_contacts = enabled_ && !out_.contacts.pairs.empty();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
    const char* name = e->Attribute("name");
    throw InputError(fmt::format("{}:{}: <{}{}>: {}", source_, e->GetLineNum(), e->Name(),
                                 name ? fmt::format(" name=\"{}\"", name) : std::string(), what));
  }
  const char* attr(const XMLElement* g, const char* name) const {
    if (const char* v = g->Attribute(name)) return v;
    return default_geom_ ? default_geom_->Attribute(name) : nullptr;
  }
  std::vector<double> numbers(const XMLElement* g, const char* name) const {
    std::vector<double> v;
    if (const char* text = attr(g, name)) {
      std::istringstream in(text);
      double x = 0.0;
      while (in >> x) v.push_back(x);
    }
    return v;
  }
  // A contact setting that must keep MuJoCo's default (the only value modelled).
  void require_default(const XMLElement* g, const char* name, const std::vector<double>& expected) const {
    const std::vector<double> v = numbers(g, name);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (i >= expected.size() || v[i] != expected[i])
        fail(g, fmt::format("{}=\"{}\": contacts are modelled with MuJoCo's default only", name, attr(g, name)));
  }

  void option(const XMLElement* e) {
    if (const char* c = e->Attribute("collision"))
      if (std::string(c) == "predefined") fail(e, "collision=\"predefined\": only dynamic contacts are modelled");
    if (const char* c = e->Attribute("cone"))
      if (std::string(c) != "pyramidal") fail(e, fmt::format("cone=\"{}\": only pyramidal cones are modelled", c));
    if (const char* t = e->Attribute("timestep")) out_.contacts.settings.timestep = std::stod(t);
    if (const char* r = e->Attribute("impratio")) out_.contacts.settings.impratio = std::stod(r);
    for (const char* a : {"o_margin", "o_solref", "o_solimp"})
      if (e->Attribute(a)) fail(e, fmt::format("{}: contact overrides are not modelled", a));
    for (const XMLElement* f = e->FirstChildElement("flag"); f; f = f->NextSiblingElement("flag")) {
      const auto off = [&](const char* a) { const char* v = f->Attribute(a); return v && std::string(v) == "disable"; };
      const auto on = [&](const char* a) { const char* v = f->Attribute(a); return v && std::string(v) == "enable"; };
      if (off("contact") || off("constraint")) enabled_ = false;
      if (off("filterparent")) fail(f, "filterparent=\"disable\": only MuJoCo's parent filter is modelled");
      if (on("override")) fail(f, "override=\"enable\": contact overrides are not modelled");
    }
  }

  void contact(const XMLElement* e) {
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string(c->Name()) == "pair") fail(c, "predefined contact pairs are not modelled");
      if (std::string(c->Name()) != "exclude") fail(c, "not part of the imported contact subset");
      out_.contacts.excluded.emplace_back(body_of(c, "body1"), body_of(c, "body2"));
    }
  }
  int body_of(const XMLElement* c, const char* a) const {
    const char* n = c->Attribute(a);
    if (!n) fail(c, fmt::format("{}: expected a body name", a));
    if (std::string(n) == "world") return -1;
    const auto it = rep_.find(n);
    if (it == rep_.end()) fail(c, fmt::format("{}=\"{}\": no such body", a, n));
    return it->second;
  }

  // Bodies: `rep` is the moving body our model gives this MJCF body's parent
  // (-1: the world), `offset` the MJCF frame's origin in rep's frame.
  void children(const XMLElement* e, int rep, const Vec3& offset) {
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "geom") geom(c, rep, offset);
      if (tag != "body") continue;
      const std::string name = c->Attribute("name") ? c->Attribute("name") : fmt::format("body_line_{}", c->GetLineNum());
      const std::vector<double> p = numbers(c, "pos");
      const Vec3 pos = p.size() == 3 ? Vec3(p[0], p[1], p[2]) : Vec3::Zero();
      const auto h = hinge_of_.find(name);
      if (h != hinge_of_.end()) {  // a moving body: its frame is its last hinge's
        rep_[name] = h->second;
        parent_rep_[h->second] = rep;
        children(c, h->second, Vec3::Zero());
      } else {  // welded to its parent
        rep_[name] = rep;
        children(c, rep, offset + pos);
      }
    }
  }

  void geom(const XMLElement* g, int body, const Vec3& offset) {
    const std::vector<double> ct = numbers(g, "contype"), ca = numbers(g, "conaffinity");
    ContactGeom c;
    c.contype = ct.empty() ? 1 : static_cast<int>(ct[0]);
    c.conaffinity = ca.empty() ? 1 : static_cast<int>(ca[0]);
    if (c.contype == 0 && c.conaffinity == 0) return;  // never collides
    const std::string type = attr(g, "type") ? attr(g, "type") : "sphere";
    if (type != "sphere" && type != "capsule" && type != "cylinder")
      fail(g, fmt::format("type=\"{}\": contacts are modelled for sphere, capsule and cylinder geoms only", type));
    require_default(g, "condim", {3});
    require_default(g, "friction", {1.0, 0.005, 0.0001});
    require_default(g, "solref", {0.02, 1.0});
    require_default(g, "solimp", {0.9, 0.95, 0.001, 0.5, 2.0});
    require_default(g, "margin", {0.0});
    require_default(g, "gap", {0.0});
    require_default(g, "priority", {0.0});
    require_default(g, "solmix", {1.0});
    for (const char* a : {"quat", "euler", "axisangle", "xyaxes", "zaxis"})
      if (attr(g, a)) fail(g, fmt::format("{}: a rotated geom frame is not imported (use fromto)", a));
    const std::vector<double> size = numbers(g, "size"), ft = numbers(g, "fromto"), pos = numbers(g, "pos");
    if (size.empty() || size[0] <= 0.0) fail(g, "size: expected a radius > 0");
    c.name = g->Attribute("name") ? g->Attribute("name") : fmt::format("geom_line_{}", g->GetLineNum());
    c.body = body;
    c.radius = size[0];
    if (type == "sphere") {
      c.pos = offset + (pos.size() == 3 ? Vec3(pos[0], pos[1], pos[2]) : Vec3::Zero());
    } else if (ft.size() == 6) {
      const Vec3 a(ft[0], ft[1], ft[2]), b(ft[3], ft[4], ft[5]);
      if ((b - a).norm() <= 0.0) fail(g, "fromto: the two ends coincide");
      c.shape = ContactGeom::Shape::capsule;
      c.pos = offset + 0.5 * (a + b);
      c.axis = (b - a).normalized();
      c.half_length = 0.5 * (b - a).norm();
    } else {
      if (size.size() < 2) fail(g, "size: expected a radius and a half-length");
      c.shape = ContactGeom::Shape::capsule;
      c.pos = offset + (pos.size() == 3 ? Vec3(pos[0], pos[1], pos[2]) : Vec3::Zero());
      c.half_length = size[1];
    }
    out_.contacts.geoms.push_back(c);
  }

  std::vector<int> filter_parent_of(const Model& model) const {
    std::vector<int> parent(model.parent.begin(), model.parent.end());
    for (const auto& [body, rep] : parent_rep_) parent[static_cast<std::size_t>(body)] = rep;
    return parent;
  }

  std::string source_;
  std::map<std::string, int> hinge_of_;  // MJCF body -> its last hinge (our body)
  std::map<std::string, int> rep_;       // every MJCF body -> the moving body it rides on
  std::map<int, int> parent_rep_;        // our body -> the moving body of its MJCF parent
  const XMLElement* default_geom_ = nullptr;
  bool enabled_ = true;
  MjcfContacts out_;
};

}  // namespace

MjcfContacts mjcf_contacts(const std::string& xml, const std::string& source, const MjcfImport& import,
                           const Model& model) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(fmt::format("{}: malformed XML: {}", source, doc.ErrorStr()));
  return ContactParser(source, import).run(doc, model);
}

MjcfContacts load_mjcf_contacts(const std::string& path, const MjcfImport& import, const Model& model) {
  return mjcf_contacts(read_model_text(path), path, import, model);
}

std::shared_ptr<const ContactModel> task_contact_model(const Model& model, const std::string& model_file,
                                                       const Vec3& target) {
  if (!model_file.empty() && is_mjcf_file(model_file)) {
    MjcfContacts c = load_mjcf_contacts(model_file, load_mjcf_file(model_file), model);
    if (!c.has_contacts) {
      c.contacts.geoms.clear();
      c.contacts.finalize(model);
    }
    return std::make_shared<const ContactModel>(std::move(c.contacts));
  }
  WhipGeometry g;
  if (model.summary.node_radius > 0.0) g.node_radius = model.summary.node_radius;
  return std::make_shared<const ContactModel>(whip_contact_model(model, g, &target));
}

}  // namespace whip

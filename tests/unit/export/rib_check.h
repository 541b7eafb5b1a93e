// A checker of RIB text (RenderMan Interface Specification 3.2, the ASCII binding),
// independent of the writer: tokens (requests, numbers, strings, arrays, comments),
// every request known, Begin/End blocks balanced, and the array lengths the geometry
// requests imply (PointsPolygons, SubdivisionMesh with its tags, Curves).
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace slv::test {

struct RibValue {
  enum Kind { Number, String, Array } kind = Number;
  double number = 0;
  std::string text;
  std::vector<RibValue> items;  // an array: numbers or strings
};

struct RibRequest {
  std::string name;
  std::vector<RibValue> args;
  int line = 0;
};

struct RibCheck {
  std::vector<RibRequest> requests;
  std::vector<std::string> problems;
  std::map<std::string, int> counts;  // requests by name

  explicit RibCheck(const std::string& text) {
    parse(text);
    check();
  }

  bool ok() const { return problems.empty(); }

 private:
  void problem(int line, const std::string& what) { problems.push_back("line " + std::to_string(line) + ": " + what); }

  void parse(const std::string& t) {
    size_t i = 0;
    int line = 1;
    auto value = [&](auto&& self) -> RibValue {
      RibValue v;
      if (t[i] == '"') {
        v.kind = RibValue::String;
        for (++i; i < t.size() && t[i] != '"'; ++i) {
          if (t[i] == '\\' && i + 1 < t.size()) ++i;
          v.text += t[i];
        }
        ++i;
        return v;
      }
      if (t[i] == '[') {
        v.kind = RibValue::Array;
        ++i;
        for (;;) {
          while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) line += t[i++] == '\n';
          if (i >= t.size()) { problem(line, "unterminated array"); return v; }
          if (t[i] == ']') { ++i; return v; }
          RibValue item = self(self);
          if (item.kind == RibValue::Array) problem(line, "nested array");
          v.items.push_back(item);
        }
      }
      size_t end = i;
      while (end < t.size() && !std::isspace(static_cast<unsigned char>(t[end])) && t[end] != '[' && t[end] != ']' &&
             t[end] != '"')
        ++end;
      const std::string word = t.substr(i, end - i);
      char* stop = nullptr;
      v.number = std::strtod(word.c_str(), &stop);
      if (word.empty() || *stop) problem(line, "not a number: '" + word + "'");
      i = end;
      return v;
    };
    while (i < t.size()) {
      const char c = t[i];
      if (c == '\n') { ++line; ++i; continue; }
      if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
      if (c == '#') { while (i < t.size() && t[i] != '\n') ++i; continue; }
      if (std::isalpha(static_cast<unsigned char>(c))) {
        size_t end = i;
        while (end < t.size() && std::isalnum(static_cast<unsigned char>(t[end]))) ++end;
        RibRequest r;
        r.name = t.substr(i, end - i);
        r.line = line;
        requests.push_back(r);
        i = end;
        continue;
      }
      if (requests.empty()) { problem(line, "a value before any request"); ++i; continue; }
      requests.back().args.push_back(value(value));
    }
  }

  // The parameter list after `fixed` positional arguments: "name" value pairs.
  std::map<std::string, RibValue> params(const RibRequest& r, size_t fixed) {
    std::map<std::string, RibValue> p;
    if (r.args.size() < fixed) { problem(r.line, r.name + ": fewer than " + std::to_string(fixed) + " arguments"); return p; }
    for (size_t k = fixed; k < r.args.size(); k += 2) {
      if (r.args[k].kind != RibValue::String || k + 1 >= r.args.size()) { problem(r.line, r.name + ": bad parameter list"); break; }
      p[r.args[k].text] = r.args[k + 1];
    }
    return p;
  }
  static size_t sum(const RibValue& a) {
    size_t s = 0;
    for (const RibValue& v : a.items) s += size_t(v.number);
    return s;
  }
  static size_t max_plus_one(const RibValue& a) {
    size_t m = 0;
    for (const RibValue& v : a.items) m = std::max(m, size_t(v.number) + 1);
    return m;
  }
  bool array(const RibRequest& r, size_t k) {
    if (k < r.args.size() && r.args[k].kind == RibValue::Array) return true;
    problem(r.line, r.name + ": argument " + std::to_string(k + 1) + " is not an array");
    return false;
  }

  void check() {
    static const std::set<std::string> known = {
        "version", "Display", "Format", "Projection", "ScreenWindow", "Clipping", "Imager", "Scale", "ConcatTransform",
        "Transform", "Translate", "Rotate", "WorldBegin", "WorldEnd", "AttributeBegin", "AttributeEnd", "TransformBegin",
        "TransformEnd", "FrameBegin", "FrameEnd", "LightSource", "Illuminate", "Attribute", "Color", "Opacity", "Surface",
        "Displacement", "Option", "Sides", "ShadingRate", "PointsPolygons", "SubdivisionMesh", "Curves", "Polygon",
        "Sphere", "Identity", "Orientation", "ReverseOrientation", "Declare", "PixelSamples", "Exposure"};
    std::vector<std::string> stack;
    for (const RibRequest& r : requests) {
      ++counts[r.name];
      if (!known.count(r.name)) problem(r.line, "unknown request '" + r.name + "'");
      const std::string n = r.name;
      if (n.size() > 5 && n.compare(n.size() - 5, 5, "Begin") == 0) stack.push_back(n.substr(0, n.size() - 5));
      if (n.size() > 3 && n.compare(n.size() - 3, 3, "End") == 0) {
        const std::string what = n.substr(0, n.size() - 3);
        if (stack.empty() || stack.back() != what) problem(r.line, n + " closes " + (stack.empty() ? "nothing" : stack.back() + "Begin"));
        else stack.pop_back();
      }
      if (n == "ConcatTransform" || n == "Transform")
        if (array(r, 0) && r.args[0].items.size() != 16) problem(r.line, n + ": not 16 numbers");
      if (n == "PointsPolygons" && array(r, 0) && array(r, 1)) {
        auto p = params(r, 2);
        if (sum(r.args[0]) != r.args[1].items.size()) problem(r.line, "PointsPolygons: nvertices do not sum to the vertex ids");
        const size_t nv = max_plus_one(r.args[1]);
        if (!p.count("P") || p["P"].items.size() != 3 * nv) problem(r.line, "PointsPolygons: P is not 3 x (max id + 1)");
        if (p.count("N") && p["N"].items.size() != 3 * nv) problem(r.line, "PointsPolygons: N does not match P");
        if (p.count("st") && p["st"].items.size() != 2 * nv) problem(r.line, "PointsPolygons: st does not match P");
      }
      if (n == "SubdivisionMesh") {
        if (r.args.empty() || r.args[0].kind != RibValue::String) { problem(r.line, "SubdivisionMesh: no scheme"); continue; }
        bool arrays = true;
        for (size_t k = 1; k <= 6; ++k) arrays = arrays && array(r, k);
        if (!arrays) continue;
        auto p = params(r, 7);
        const RibValue &nverts = r.args[1], &ids = r.args[2], &tags = r.args[3], &nargs = r.args[4],
                       &ints = r.args[5], &floats = r.args[6];
        if (sum(nverts) != ids.items.size()) problem(r.line, "SubdivisionMesh: nvertices do not sum to the vertex ids");
        if (!p.count("P") || p["P"].items.size() != 3 * max_plus_one(ids)) problem(r.line, "SubdivisionMesh: P size");
        if (nargs.items.size() != 2 * tags.items.size()) { problem(r.line, "SubdivisionMesh: nargs is not 2 per tag"); continue; }
        size_t ni = 0, nf = 0;
        for (size_t k = 0; k < tags.items.size(); ++k) {
          const std::string& tag = tags.items[k].text;
          const size_t a = size_t(nargs.items[2 * k].number), b = size_t(nargs.items[2 * k + 1].number);
          ++counts["tag:" + tag];
          // Arities, RiSpec 3.2 section 5.5: a crease is a chain of >= 2 vertices with one
          // sharpness; a corner n vertices with 1 or n; interpolateboundary none.
          if (tag == "crease" && (a < 2 || b != 1)) problem(r.line, "crease tag arity");
          if (tag == "corner" && (a < 1 || (b != 1 && b != a))) problem(r.line, "corner tag arity");
          if (tag == "interpolateboundary" && (a != 0 || b != 0)) problem(r.line, "interpolateboundary arity");
          if (tag != "crease" && tag != "corner" && tag != "interpolateboundary" && tag != "hole")
            problem(r.line, "unknown tag " + tag);
          ni += a;
          nf += b;
        }
        if (ni != ints.items.size() || nf != floats.items.size()) problem(r.line, "SubdivisionMesh: tag argument counts");
      }
      if (n == "Curves" && r.args.size() >= 3 && array(r, 1)) {
        auto p = params(r, 3);
        if (!p.count("P") || p["P"].items.size() != 3 * sum(r.args[1])) problem(r.line, "Curves: P size");
      }
    }
    if (!stack.empty()) problem(0, stack.back() + "Begin is never closed");
  }
};

}  // namespace slv::test

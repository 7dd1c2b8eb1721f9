// Tested by tests/synth/remix_glb_test.cpp (the remix folder's contact sheet).
#include "partsynth/synth/remix/contact_sheet.h"

#include <cstdio>
#include <initializer_list>
#include <string_view>

namespace partsynth {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number(const nlohmann::json& v) {
  if (!v.is_number()) return "∞";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v.get<double>());
  return buf;
}

}  // namespace

std::string contact_sheet_html(const nlohmann::json& doc) {
  // Built by appending pieces (GCC 12 warns falsely on "literal" + std::string temporaries).
  std::string h;
  auto add = [&h](std::initializer_list<std::string_view> parts) {
    for (std::string_view p : parts) h.append(p);
  };
  const nlohmann::json& st = doc["stats"];
  add(
      {"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<title>partsynth remix</title>\n<style>body{font:13px sans-serif;margin:16px;color:#222}"
       ".grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(220px,1fr));gap:12px}"
       ".card{border:1px solid #ccc;border-radius:6px;padding:8px}.card "
       "img{width:160px;height:160px;"
       "display:block;margin:auto}table{border-collapse:collapse;width:100%;font-size:11px}"
       "td{padding:1px "
       "4px}.fail{color:#b00}.na{color:#888}h1{font-size:18px}</style></head><body>\n"});
  add({"<h1>partsynth remix of ", escape(doc["database"].get<std::string>()), "</h1>\n<p>seed ",
       std::to_string(doc["seed"].get<std::uint64_t>()), ": ",
       std::to_string(st["kept"].get<int>()), " shapes kept of ",
       std::to_string(st["candidates"].get<int>()), " candidates (",
       std::to_string(st["built"].get<int>()),
       " built). Share of built candidates passing each check:"});
  for (auto it = st["share_of_built"].begin(); it != st["share_of_built"].end(); ++it)
    add({" ", escape(it.key()), " ",
         std::to_string(static_cast<int>(it.value().get<double>() * 100 + 0.5)), "%"});
  add({".</p>\n<div class=\"grid\">\n"});
  for (const auto& s : doc["shapes"]) {
    const std::string name = escape(s["name"].get<std::string>());
    add({"<div class=\"card\" id=\"", name, "\"><a href=\"", name, ".glb\"><img src=\"thumbs/",
         name, ".png\" alt=\"", name, "\"></a>\n<b>", name, "</b> from ",
         escape(s["base"].get<std::string>()), "<br>sources:"});
    for (const auto& src : s["sources"]) add({" ", escape(src.get<std::string>())});
    add({"<br>changed:"});
    for (const auto& r : s["relations"]) add({" ", escape(r.get<std::string>())});
    add({"\n<table>"});
    for (auto it = s["checks"].begin(); it != s["checks"].end(); ++it) {
      const auto& c = it.value();
      const char* cls = !c["applies"].get<bool>() ? "na" : c["pass"].get<bool>() ? "" : "fail";
      add({"<tr class=\"", cls, "\"><td>", escape(it.key()), "</td><td>", number(c["value"]),
           "</td><td>", escape(c["rule"].get<std::string>()), " ", number(c["threshold"]),
           "</td></tr>"});
    }
    add({"</table></div>\n"});
  }
  add({"</div>\n</body></html>\n"});
  return h;
}

}  // namespace partsynth

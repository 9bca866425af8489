// Label text: the "_{...}" / "^{...}" markup, escaping, width estimates and wrapping.
#include <cstdio>

#include "api/render_svg_internal.hpp"

namespace rollres::api::svg {
namespace detail {
namespace {

// Decodes one UTF-8 code point at s[i] (advancing i); a stray byte counts as one character.
unsigned next_code_point(const std::string& s, std::size_t& i) {
  const auto c = static_cast<unsigned char>(s[i++]);
  if (c < 0x80) return c;
  const int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
  unsigned cp = c & (0x3Fu >> extra);
  for (int k = 0; k < extra && i < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3Fu);
  return cp;
}

// The advance of one character in em: upper bounds of DejaVu Sans's widths by class.
double advance_em(unsigned cp) {
  static constexpr std::string_view narrow = " .,:;'|!()[]{}ijlftr-/\\";
  if (cp < 0x80 && narrow.find(static_cast<char>(cp)) != std::string_view::npos) return 0.42;
  if (cp == 'm' || cp == 'w' || cp == 'M' || cp == 'W' || cp == '%' || cp == '@') return 1.0;
  if (cp >= 'A' && cp <= 'Z') return 0.8;
  if (cp < 0x80) return 0.65;
  return 0.75;  // Greek and other symbols
}

}  // namespace

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s(buf);
  if (s == "-0.00") s = "0.00";
  return s;
}

std::vector<Run> parse_label(const std::string& label) {
  std::vector<Run> runs{{"", 0}};
  for (std::size_t i = 0; i < label.size(); ++i) {
    const char c = label[i];
    const std::size_t close = (c == '_' || c == '^') && i + 1 < label.size() && label[i + 1] == '{'
                                  ? label.find('}', i + 2)
                                  : std::string::npos;
    if (close == std::string::npos) {
      runs.back().text += c;
      continue;
    }
    runs.push_back({label.substr(i + 2, close - i - 2), c == '_' ? -1 : 1});
    runs.push_back({"", 0});
    i = close;
  }
  std::vector<Run> out;
  for (Run& r : runs)
    if (!r.text.empty()) out.push_back(std::move(r));
  return out;
}

double text_width(const std::string& label, double font_size) {
  double em = 0;
  for (const Run& r : parse_label(label)) {
    double run_em = 0;
    for (std::size_t i = 0; i < r.text.size();) run_em += advance_em(next_code_point(r.text, i));
    em += r.shift == 0 ? run_em : 0.75 * run_em;
  }
  return em * font_size;
}

std::string text_element(const std::string& cls, double x, double y, const char* anchor, double font_size,
                         const std::string& label, const std::string& attrs) {
  const std::vector<Run> runs = parse_label(label);
  std::ostringstream o;
  o << "<text class=\"" << cls << "\" x=\"" << num(x) << "\" y=\"" << num(y) << "\" text-anchor=\"" << anchor
    << "\" font-size=\"" << num(font_size) << "\"" << (attrs.empty() ? "" : " " + attrs)
    // Spaces next to a tspan would be collapsed away without xml:space (librsvg drops even no-break spaces).
    << (runs.size() > 1 ? " xml:space=\"preserve\"" : "") << ">";
  const double small = 0.75 * font_size, drop = 0.3 * font_size, rise = 0.4 * font_size;
  int shift = 0;  // where the baseline is now, in the same units as dy
  for (const Run& r : runs) {
    const double target = r.shift < 0 ? drop : r.shift > 0 ? -rise : 0.0;
    const double dy = target - (shift < 0 ? drop : shift > 0 ? -rise : 0.0);
    if (r.shift == 0 && dy == 0.0) {
      o << escape(r.text);
    } else {
      o << "<tspan dy=\"" << num(dy) << "\"" << (r.shift ? " font-size=\"" + num(small) + "\"" : "") << ">"
        << escape(r.text) << "</tspan>";
    }
    shift = r.shift;
  }
  o << "</text>";
  return o.str();
}

std::vector<std::string> wrap(const std::string& text, double width, double font_size) {
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream in(text);
  while (in >> word) {
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(candidate, font_size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace detail

std::string plain(const std::string& label) {
  std::string out;
  for (const detail::Run& r : detail::parse_label(label)) out += r.text;
  return out;
}

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') break;  // not allowed in XML 1.0
        out += ch;
    }
  }
  return out;
}

}  // namespace rollres::api::svg

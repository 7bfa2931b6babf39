#pragma once
// Solver and library messages made fit for a table cell and for a deterministic report:
// one line (runs of whitespace and line breaks become one space), pointer addresses
// (0x followed by 8 or more hex digits) replaced by "0x...", at most `max_chars`
// characters (cut with "..."). The full text belongs in result.json, without addresses.
// Addresses come from libraries: Ceres prints parameter blocks with %p in its messages
// ("ParameterBlock: 0x55d4... with size 3 has at least one invalid value", Solver::Summary).
#include <cctype>
#include <string>

namespace smc {

inline std::string WithoutAddresses(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    size_t j = i + 2;
    if (text.compare(i, 2, "0x") == 0)
      while (j < text.size() && std::isxdigit(static_cast<unsigned char>(text[j]))) ++j;
    if (j - i >= 10) {
      out += "0x...";
      i = j;
    } else {
      out += text[i++];
    }
  }
  return out;
}

inline std::string OneLine(const std::string& text, size_t max_chars = 0) {
  std::string out;
  bool space = false;
  for (char c : WithoutAddresses(text)) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  if (max_chars > 3 && out.size() > max_chars) out = out.substr(0, max_chars - 3) + "...";
  return out;
}

// `text` itself when it is one line without addresses, else OneLine(text).
inline std::string AsOneLine(const std::string& text) {
  if (text.find_first_of("\n\r") == std::string::npos && text.find("0x") == std::string::npos)
    return text;
  return OneLine(text);
}

// Every string inside a JSON tree (nlohmann::json) without addresses, line breaks kept
// (result.json holds the full text of a message).
template <class Json>
void RemoveAddresses(Json& j) {
  if (j.is_string()) {
    const std::string& text = j.template get_ref<const std::string&>();
    if (text.find("0x") != std::string::npos) j = WithoutAddresses(text);
  } else if (j.is_structured()) {
    for (auto& element : j) RemoveAddresses(element);
  }
}

}  // namespace smc

#pragma once
// Text for XML and HTML: the five characters with a meaning in markup (& < > " ') as entities, so
// a campaign or metric name can never break the JUnit file of `campaign check` or the HTML
// report. (&apos; is valid in XML and HTML5.)
#include <string>

namespace flexrail::campaigns {

inline std::string markup_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace flexrail::campaigns

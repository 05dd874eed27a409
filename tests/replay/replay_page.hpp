// Reading the data back out of a replay.html: the text of <script id="replay-data"> and of
// the <script data-replay-part> elements after it, joined in order (viewer/README.md).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace firetrack::test {

inline nlohmann::json ReplayPageData(const std::string& page) {
  std::string json;
  std::size_t at = 0;
  for (const std::string open : {"<script type=\"application/json\" id=\"replay-data\">",
                                 "<script type=\"application/json\" data-replay-part>"}) {
    for (std::size_t begin = page.find(open, at); begin != std::string::npos; begin = page.find(open, at)) {
      const std::size_t end = page.find("</script>", begin);
      json.append(page, begin + open.size(), end - begin - open.size());
      at = end;
      if (open.find("id=") != std::string::npos) break;  // one first element
    }
  }
  return nlohmann::json::parse(json);
}

}  // namespace firetrack::test

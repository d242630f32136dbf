// The JSON of a frame (og frame --json): text of any bytes stays one valid document.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "og/app/frame_json.h"
#include "og/draw/frame.h"

namespace og {
namespace {

// Found by the text fuzz harness: a byte that is not UTF-8 made nlohmann::json throw out of og frame.
TEST(FrameJson, TextThatIsNotUtf8BecomesReplacementCharacters) {
  Frame frame;
  frame.AddText(P3d(0, 0, 0), std::string("a\xff" "b\x0f\xc3", 5), 12, TextAlign::Left, Style());
  const nlohmann::json j = nlohmann::json::parse(FrameToJson(frame));
  ASSERT_EQ(j["items"].size(), 1u);
  EXPECT_EQ(j["items"][0]["text"].get<std::string>(), "a\xef\xbf\xbd" "b\x0f\xef\xbf\xbd");
}

TEST(FrameJson, ValidTextIsKeptAsItIs) {
  Frame frame;
  frame.AddText(P3d(0, 0, 0), "\xce\xb3 = 30\xc2\xb0", 12, TextAlign::Left, Style());
  EXPECT_EQ(nlohmann::json::parse(FrameToJson(frame))["items"][0]["text"].get<std::string>(), "\xce\xb3 = 30\xc2\xb0");
}

}  // namespace
}  // namespace og

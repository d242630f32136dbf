// Colours: RGBA in [0, 1] and the named colours of the handbook (Black, Red, LightRed, PureRed, ...).
#pragma once
#include <string>

namespace og {
/// An RGBA colour in [0, 1]; NoColor draws nothing.
struct Color {
  float r = 0, g = 0, b = 0, a = 1;
  bool none = false;  // NoColor: draw nothing

  constexpr Color() = default;
  constexpr Color(float r_, float g_, float b_, float a_ = 1) : r(r_), g(g_), b(b_), a(a_) {}
  static constexpr Color NoneColor() {
    Color c;
    c.none = true;
    return c;
  }
  constexpr bool operator==(const Color&) const = default;
  std::string Hex() const;  // "#rrggbb"
};

// A colour between a and b: t = 0 gives a, t = 1 gives b.
Color Mix(const Color& a, const Color& b, float t);

inline constexpr Color NoColor = Color::NoneColor();
inline constexpr Color Black{0, 0, 0};
inline constexpr Color PureWhite{1, 1, 1};
inline constexpr Color White{0.96f, 0.96f, 0.94f};
inline constexpr Color Gray{0.5f, 0.5f, 0.5f};
inline constexpr Color LightGray{0.75f, 0.75f, 0.75f};
inline constexpr Color DarkGray{0.3f, 0.3f, 0.3f};
inline constexpr Color Grey = Gray;

inline constexpr Color PureRed{1, 0, 0};
inline constexpr Color Red{0.85f, 0.1f, 0.1f};
inline constexpr Color LightRed{1, 0.55f, 0.5f};
inline constexpr Color DarkRed{0.5f, 0.05f, 0.05f};

inline constexpr Color PureGreen{0, 1, 0};
inline constexpr Color Green{0.1f, 0.6f, 0.15f};
inline constexpr Color LightGreen{0.55f, 0.9f, 0.5f};
inline constexpr Color DarkGreen{0.05f, 0.35f, 0.1f};

inline constexpr Color PureBlue{0, 0, 1};
inline constexpr Color Blue{0.1f, 0.2f, 0.85f};
inline constexpr Color LightBlue{0.55f, 0.7f, 1};
inline constexpr Color DarkBlue{0.05f, 0.1f, 0.45f};

inline constexpr Color PureYellow{1, 1, 0};
inline constexpr Color Yellow{0.95f, 0.85f, 0.1f};
inline constexpr Color LightYellow{1, 1, 0.6f};
inline constexpr Color DarkYellow{0.6f, 0.55f, 0.05f};

inline constexpr Color PureMagenta{1, 0, 1};
inline constexpr Color Magenta{0.8f, 0.1f, 0.75f};
inline constexpr Color LightMagenta{1, 0.6f, 0.95f};
inline constexpr Color DarkMagenta{0.45f, 0.05f, 0.45f};

inline constexpr Color PureCyan{0, 1, 1};
inline constexpr Color Cyan{0.1f, 0.75f, 0.8f};
inline constexpr Color LightCyan{0.6f, 0.95f, 1};
inline constexpr Color DarkCyan{0.05f, 0.4f, 0.45f};

inline constexpr Color PureOrange{1, 0.5f, 0};
inline constexpr Color Orange{0.95f, 0.5f, 0.1f};
inline constexpr Color LightOrange{1, 0.75f, 0.45f};
inline constexpr Color DarkOrange{0.6f, 0.3f, 0.05f};

inline constexpr Color PurePink{1, 0.4f, 0.7f};
inline constexpr Color Pink{1, 0.6f, 0.75f};
inline constexpr Color LightPink{1, 0.8f, 0.87f};
inline constexpr Color DarkPink{0.75f, 0.3f, 0.5f};

inline constexpr Color PureBrown{0.55f, 0.27f, 0.07f};
inline constexpr Color Brown{0.6f, 0.35f, 0.15f};
inline constexpr Color LightBrown{0.8f, 0.6f, 0.4f};
inline constexpr Color DarkBrown{0.35f, 0.2f, 0.08f};

inline constexpr Color Violet{0.5f, 0.2f, 0.8f};
inline constexpr Color LightViolet{0.75f, 0.6f, 1};
inline constexpr Color DarkViolet{0.3f, 0.1f, 0.5f};

}  // namespace og

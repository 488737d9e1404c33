// The reserved words of the language, the keywords allowed in each block (for "did you mean"),
// and the nearest-keyword suggestion.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

namespace povc::grammar {

// True for every reserved word (keywords, function names, built-in constants).
bool is_reserved(std::string_view word);

// The keyword in `candidates` nearest to `word` by edit distance, if it is near enough to be a
// plausible slip (at most a third of the word's length, at least one edit); failing that, the
// shortest keyword that a word of three or more letters abbreviates (`max_trace`).
std::optional<std::string_view> nearest_keyword(std::string_view word,
                                                std::span<const std::string_view> candidates);

namespace keywords {
using sv = std::string_view;
inline constexpr std::array kStatement{
    sv("sphere"),    sv("box"),     sv("cylinder"),     sv("cone"),
    sv("plane"),     sv("quadric"), sv("triangle"),     sv("smooth_triangle"),
    sv("object"),    sv("camera"),  sv("light_source"), sv("global_settings"),
    sv("background")};
inline constexpr std::array kDirective{sv("declare"), sv("local"), sv("version")};
// The objects, for "did you mean" inside `object { ... }`.
inline constexpr std::array kShape{sv("sphere"), sv("box"),     sv("cylinder"), sv("cone"),
                                   sv("plane"),  sv("quadric"), sv("triangle"), sv("smooth_triangle"),
                                   sv("object")};
inline constexpr std::array kObjectModifier{sv("pigment"),  sv("finish"),    sv("texture"),
                                            sv("interior"), sv("translate"), sv("rotate"),
                                            sv("scale"),    sv("matrix"),    sv("no_shadow")};
inline constexpr std::array kCylinderModifier{sv("pigment"),   sv("finish"), sv("texture"), sv("interior"),
                                              sv("translate"), sv("rotate"), sv("scale"),   sv("matrix"),
                                              sv("no_shadow"), sv("open")};
inline constexpr std::array kObject{sv("sphere"),   sv("box"),       sv("cylinder"), sv("cone"),
                                    sv("plane"),    sv("quadric"),   sv("triangle"), sv("smooth_triangle"),
                                    sv("object"),   sv("pigment"),   sv("finish"),   sv("texture"),
                                    sv("interior"), sv("translate"), sv("rotate"),   sv("scale"),
                                    sv("matrix"),   sv("no_shadow")};
inline constexpr std::array kFinish{sv("ambient"),    sv("diffuse"),    sv("brilliance"), sv("phong"),
                                    sv("phong_size"), sv("specular"),   sv("roughness"),  sv("metallic"),
                                    sv("reflection"), sv("refraction"), sv("ior")};
inline constexpr std::array kColor{sv("color"), sv("colour"), sv("rgb"),     sv("rgbf"),
                                   sv("rgbt"),  sv("rgbft"),  sv("red"),     sv("green"),
                                   sv("blue"),  sv("filter"), sv("transmit")};
inline constexpr std::array kPigment = kColor;
inline constexpr std::array kTexture{sv("pigment"), sv("finish")};
inline constexpr std::array kInterior{sv("ior")};
inline constexpr std::array kCamera{sv("location"),  sv("look_at"), sv("up"),    sv("right"),
                                    sv("direction"), sv("sky"),     sv("angle"), sv("perspective"),
                                    sv("translate"), sv("rotate"),  sv("scale"), sv("matrix")};
inline constexpr std::array kLight{sv("color"),  sv("colour"), sv("rgb"),   sv("rgbf"), sv("rgbt"),
                                   sv("rgbft"),  sv("red"),    sv("green"), sv("blue"), sv("translate"),
                                   sv("rotate"), sv("scale"),  sv("matrix")};
inline constexpr std::array kGlobal{sv("ambient_light"), sv("max_trace_level"), sv("adc_bailout"),
                                    sv("assumed_gamma")};
inline constexpr std::array kBackground = kColor;
inline constexpr std::array kExpression{
    sv("abs"),   sv("sqrt"), sv("pow"),   sv("sin"),     sv("cos"),     sv("tan"),   sv("asin"), sv("acos"),
    sv("atan2"), sv("min"),  sv("max"),   sv("radians"), sv("degrees"), sv("floor"), sv("ceil"), sv("mod"),
    sv("exp"),   sv("log"),  sv("pi"),    sv("x"),       sv("y"),       sv("z"),     sv("t"),    sv("u"),
    sv("v"),     sv("true"), sv("false"), sv("yes"),     sv("no"),      sv("on"),    sv("off")};
// Words that later POV-Ray features reserve: not accepted yet, but not usable as names either.
inline constexpr std::array kLater{
    sv("include"), sv("ifdef"),     sv("ifndef"),     sv("if"),          sv("else"),         sv("end"),
    sv("while"),   sv("for"),       sv("macro"),      sv("switch"),      sv("case"),         sv("range"),
    sv("break"),   sv("undef"),     sv("default"),    sv("union"),       sv("intersection"), sv("difference"),
    sv("merge"),   sv("inverse"),   sv("torus"),      sv("disc"),        sv("polygon"),      sv("mesh"),
    sv("checker"), sv("gradient"),  sv("color_map"),  sv("colour_map"),  sv("normal"),       sv("sky_sphere"),
    sv("fog"),     sv("spotlight"), sv("area_light"), sv("image_width"), sv("image_height"), sv("clock"),
    sv("array"),   sv("hollow"),    sv("transform"),  sv("orthographic")};
// The directives among them, for "did you mean" after '#'.
inline constexpr std::array kLaterDirective{
    sv("include"), sv("ifdef"),  sv("ifndef"), sv("if"),    sv("else"),  sv("end"),   sv("while"),  sv("for"),
    sv("macro"),   sv("switch"), sv("case"),   sv("range"), sv("break"), sv("undef"), sv("default")};

}  // namespace keywords

}  // namespace povc::grammar

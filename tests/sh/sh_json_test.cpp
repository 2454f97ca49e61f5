#include "envlight/sh/sh_json.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/sh/basis.h"

namespace envlight::sh {
namespace {

ShFile sampleFile() {
  ShFile f;
  f.model.residual = ShRgb(3);
  for (int k = 0; k < coefficientCount(3); ++k)
    f.model.residual.coeffs[k] = {k * 0.1, -k / 3.0, std::sqrt(k + 0.5)};
  Light sun;
  sun.type = LightType::Sphere;
  sun.direction = glm::normalize(glm::dvec3(0.2, 1.0, 0.1));
  sun.angularRadius = 0.01;
  sun.intensity = 7.0;
  f.model.lights.push_back(sun);
  f.sourceFile = "maps/studio.exr";
  return f;
}

TEST(ShJson, RoundTripsTheModelAndStatesItsBasis) {
  const ShFile f = sampleFile();
  const std::string text = toShJson(f);
  const ShFile back = readShJson(text, "mem.json");
  ASSERT_EQ(back.model.residual.order, 3);
  for (int k = 0; k < coefficientCount(3); ++k)
    EXPECT_EQ(back.model.residual.coeffs[k], f.model.residual.coeffs[k]);
  ASSERT_EQ(back.model.lights.size(), 1u);
  EXPECT_EQ(back.sourceFile, "maps/studio.exr");
  for (const glm::dvec3& n : fibonacciSphere(20)) {
    EXPECT_NEAR(back.model.irradiance(n).r, f.model.irradiance(n).r, 1e-12);
  }
  for (const char* s : {"\"polar_axis\": \"+Y\"", "Y11 = -0.488603 z", "condon_shortley_phase",
                        "\"coefficients\"", "\"window\"", "\"report\"", "\"lights\""}) {
    EXPECT_NE(text.find(s), std::string::npos) << s;
  }
}

TEST(ShJson, CoefficientsHoldTheLightsBandLimited) {
  const ShFile f = sampleFile();
  const ShRgb combined = f.combinedCoefficients();
  const ShRgb light = projectLight(f.model.lights[0], {}, 3);
  for (int k = 0; k < coefficientCount(3); ++k) {
    EXPECT_NEAR(combined.coeffs[k].g, f.model.residual.coeffs[k].g + light.coeffs[k].g, 1e-12);
  }
}

std::string errorOf(const std::string& text) {
  try {
    readShJson(text, "bad.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_EQ(e.subject(), "bad.json");
    return e.what();
  }
  ADD_FAILURE() << "parsed: " << text;
  return "";
}

TEST(ShJson, MalformedAndMistypedFilesNameTheProblem) {
  EXPECT_NE(errorOf("{\n\"format\": \"envlight-sh\",\n\"order\": 1,,\n}").find("line 3"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"format\": \"other\"}").find("format"), std::string::npos);
  EXPECT_NE(errorOf("{\"format\": \"envlight-sh\", \"order\": -1}").find("order"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"format\": \"envlight-sh\", \"order\": 1, \"coefficients\": [[1,2,3]]}")
                .find("4 [r, g, b]"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"format\": \"envlight-sh\", \"order\": 0, \"coefficients\": [[1,\"a\",3]]}")
                .find("coefficients[0]"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"format\": \"envlight-sh\", \"order\": 0, \"coefficients\": [[1,2,3]], "
                    "\"source\": {\"file\": 7}}")
                .find("source.file"),
            std::string::npos);
}

}  // namespace
}  // namespace envlight::sh

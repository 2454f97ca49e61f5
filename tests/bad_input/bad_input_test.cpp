// The bad-input corpus through the built CLI: every case asserts the exit code (1 usage,
// 2 bad input, 3 runtime), an `envlight: error:` message naming the file (or option) and
// the problem, and that the case's output folder is left empty -- no output, no
// temporary. Complements tests/cli/cli_test.cpp (BadRequestsFailClearlyAndWriteNothing),
// whose cases are not repeated here.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "generated_inputs.h"
#include "tests/cli/cli_run.h"
#include "tests/test_paths.h"

namespace envlight::test {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  const char* name;  // the GoogleTest case name
  // Arguments; {c} is the committed corpus, {g} the generated inputs, {o} the case's own
  // output folder, which must be empty afterwards.
  std::string args;
  int exitCode;
  std::vector<std::string> messages;  // each must appear in the output
};

std::string expand(std::string text, const fs::path& generated, const fs::path& out) {
  const std::pair<std::string, std::string> keys[] = {
      {"{c}", ENVLIGHT_BAD_INPUT_CORPUS}, {"{g}", generated.string()}, {"{o}", out.string()}};
  for (const auto& [key, value] : keys) {
    for (std::size_t at; (at = text.find(key)) != std::string::npos;)
      text.replace(at, key.size(), value);
  }
  return text;
}

const std::string kFurnace = ENVLIGHT_SOURCE_DIR "/envmaps/furnace.exr";
const std::string kOcc = "occlusion --scene torus -o {o}/o.json ";
const std::string kRender = "render --scene torus --size 16x16 -o {o}/r.png ";
const std::string kOccMesh = "occlusion -o {o}/o.json --mesh ";
const std::string kRenderMesh = "render --size 16x16 -o {o}/r.png --mesh ";
const std::string kBake = "bake " + kFurnace + " --order 1 --format latlong --size 4 -o {o}/b ";
const std::string kEval = "sh eval {c}/valid_sh.json --dirs ";

const std::vector<BadInput> kCases = {
    // Environment images: empty, garbage, truncated, huge declared sizes, NaN/Inf pixels.
    {"EmptyExr", "bake {c}/empty.exr -o {o}/b", 2, {"empty.exr: ", "empty"}},
    {"EmptyHdr",
     "occlusion --scene torus --env {c}/empty.hdr -o {o}/o.json",
     2,
     {"empty.hdr: ", "empty"}},
    {"GarbageExr", "bake {c}/garbage.exr -o {o}/b", 2, {"garbage.exr: ", "cannot read image"}},
    {"GarbageHdr",
     "render --scene torus --size 8x8 --env {c}/garbage.hdr -o {o}/r.png",
     2,
     {"garbage.hdr: ", "cannot read image"}},
    {"TruncatedExr", "bake {g}/truncated.exr -o {o}/b", 2, {"truncated.exr: "}},
    {"TruncatedHdr", "bake {c}/truncated.hdr -o {o}/b", 2, {"truncated.hdr: "}},
    {"HugeExrHeader",
     "bake {g}/huge_header.exr -o {o}/b",
     2,
     {"huge_header.exr: ", "200000x100000", "223.5 GiB", "limit"}},
    // A 2 GB string attribute OpenEXR would allocate first (found by fuzz_environment).
    {"HugeExrAttribute",
     "bake {c}/huge_attribute.exr -o {o}/b",
     2,
     {"huge_attribute.exr: ", "attribute 'software' declares 1200000000 bytes"}},
    // A 2 GB text chunk libpng would allocate and clear first (found by fuzz_environment).
    {"HugePngChunk",
     "bake {c}/huge_chunk.png -o {o}/b",
     2,
     {"huge_chunk.png: ", "PNG chunk 'tEXt' declares 2113929302 bytes"}},
    {"HugeHdrHeader",
     "bake {c}/huge.hdr -o {o}/b",
     2,
     {"huge.hdr: ", "2000000x1000000", "GiB", "limit"}},
    {"NanPixelsOcclusion",
     "occlusion --scene torus --env {g}/nan.exr -o {o}/o.json",
     2,
     {"nan.exr: ", "non-finite"}},
    {"InfPixelsExactEval",
     "sh eval --exact --env {g}/inf.exr --dirs {c}/valid_dirs.txt",
     2,
     {"inf.exr: ", "non-finite"}},
    {"InfPixelsBake", "bake {g}/inf.exr -o {o}/b", 2, {"inf.exr: ", "non-finite"}},
    {"TinyMapHighOrderAuto",
     "bake {g}/tiny.exr --order 32 -o {o}/b",
     2,
     {"tiny.exr: ", "highest it supports is 1"}},
    {"EnvIsAFolder", "bake {c} -o {o}/b", 2, {"corpus: ", "folder"}},

    // Meshes: empty, face-less, out-of-range indices, non-finite vertices, absurd PLY counts.
    {"EmptyObj", kOccMesh + "{c}/empty.obj", 2, {"empty.obj: ", "empty"}},
    {"FacelessObj", kOccMesh + "{c}/faceless.obj", 2, {"faceless.obj: ", "no faces"}},
    {"OutOfRangeObj", kOccMesh + "{c}/out_of_range.obj", 2, {"out_of_range.obj: "}},
    {"OutOfRangePly", kRenderMesh + "{c}/out_of_range.ply", 2, {"out_of_range.ply: "}},
    {"NanVertexObj",
     kOccMesh + "{c}/nan_vertex.obj",
     2,
     {"nan_vertex.obj: ", "non-finite position"}},
    {"InfVertexObj",
     kRenderMesh + "{c}/inf_vertex.obj",
     2,
     {"inf_vertex.obj: ", "non-finite position"}},
    {"AbsurdPlyVertexCount",
     kOccMesh + "{c}/absurd_vertices.ply",
     2,
     {"absurd_vertices.ply: ", "99999999999", "vertex"}},
    {"AbsurdPlyFaceCount",
     kOccMesh + "{c}/absurd_faces.ply",
     2,
     {"absurd_faces.ply: ", "4000000000", "face"}},
    // A skin without inverseBindMatrices, which assimp 5.2 dereferences null (found by
    // fuzz_mesh): refused before assimp.
    {"GltfSkinWithoutInverseBind",
     kOccMesh + "{c}/skin_without_inverse_bind.gltf",
     2,
     {"skin_without_inverse_bind.gltf: ", "skin 0", "inverseBindMatrices"}},
    // A glTF assimp 5.2 reads null on, which no check before it catches (found by
    // fuzz_mesh): assimp runs in a child process, and its crash is this file's error.
    {"GltfThatCrashesAssimp",
     kOccMesh + "{c}/skin_assimp_crashes_on.gltf",
     2,
     {"skin_assimp_crashes_on.gltf: ", "cannot read mesh: assimp crashed (signal"}},
    // An OFF header whose face count assimp 5.2 allocates before reading (found by
    // fuzz_mesh): refused before assimp.
    {"AbsurdOffFaceCount",
     kOccMesh + "{c}/absurd_faces.off",
     2,
     {"absurd_faces.off: ", "OFF header", "99999999999"}},
    // A header assimp 5.2 loops on forever (found by fuzz_mesh): refused before assimp.
    {"PlyWithoutEndHeader",
     kOccMesh + "{c}/no_end_header.ply",
     2,
     {"no_end_header.ply: ", "no end_header"}},
    {"PlyWithoutFaces",
     kRenderMesh + "{c}/no_face_element.ply",
     2,
     {"no_face_element.ply: ", "no face element"}},
    // A PLY whose faces make assimp 5.2 abort in triangulation (found by fuzz_mesh).
    {"PlyThatAbortedAssimp",
     kOccMesh + "{c}/triangulate_assert.ply",
     2,
     {"triangulate_assert.ply: "}},
    {"TruncatedBinaryPly", kOccMesh + "{c}/truncated.ply", 2, {"truncated.ply: "}},
    // A second vertex element makes assimp 5.2 write past its buffer (found by fuzz_mesh).
    {"PlyWithTwoVertexElements",
     kOccMesh + "{c}/duplicate_vertex_element.ply",
     2,
     {"duplicate_vertex_element.ply: ", "vertex element twice (lines 3 and 7)"}},
    {"MeshIsAFolder", kOccMesh + "{c}", 2, {"corpus: ", "is a folder"}},
    {"MeshAndScene",
     "occlusion --scene torus --mesh {c}/faceless.obj -o {o}/o.json",
     1,
     {"--mesh", "--scene"}},

    // lights.json: syntax (with the line), types, ranges, unknown types and fields.
    {"LightsMalformed",
     kBake + "--lights {c}/lights_malformed.json",
     2,
     {"lights_malformed.json: ", "line 4", "malformed JSON"}},
    {"LightsNanLiteral",
     kOcc + "--lights {c}/lights_nan_literal.json",
     2,
     {"lights_nan_literal.json: ", "line 2", "malformed JSON"}},
    {"LightsNulByte",
     kBake + "--lights {c}/lights_nul_byte.json",
     2,
     {"lights_nul_byte.json: ", "line 2", "NUL byte"}},
    {"LightsMistyped",
     kBake + "--lights {c}/lights_mistyped.json",
     2,
     {"lights_mistyped.json: ", "lights[0].position", "line 3", "array of 3 numbers"}},
    {"LightsUnknownType",
     kOcc + "--lights {c}/lights_unknown_type.json",
     2,
     {"lights_unknown_type.json: ", "lights[0].type", "line 2", "unknown light type 'laser'"}},
    {"LightsNegativeRadius",
     kRender + "--lights {c}/lights_negative_radius.json",
     2,
     {"lights_negative_radius.json: ", "lights[0].radius", "line 2", "-0.5"}},
    {"LightsZeroDirection",
     kBake + "--lights {c}/lights_zero_direction.json",
     2,
     {"lights_zero_direction.json: ", "lights[0].direction", "non-zero direction"}},
    {"LightsUnknownField",
     kBake + "--lights {c}/lights_unknown_field.json",
     2,
     {"lights_unknown_field.json: ", "lights[0].colour", "is not a field"}},
    {"LightsOverflow",
     kBake + "--lights {c}/lights_overflow.json",
     2,
     {"lights_overflow.json: ", "line 2", "1e999"}},
    {"LightsConeOutOfRange",
     kOcc + "--lights {c}/lights_cone_range.json",
     2,
     {"lights_cone_range.json: ", "lights[0].cone_angle_deg", "[0, 180]", "270"}},
    {"LightsNotAnArray",
     kBake + "--lights {c}/lights_not_array.json",
     2,
     {"lights_not_array.json: ", "'lights'", "array"}},
    {"LightsString",
     kBake + "--lights {c}/lights_string.json",
     2,
     {"lights_string.json: ", "array"}},
    {"LightsTooMany",
     kBake + "--lights {g}/too_many_lights.json",
     2,
     {"too_many_lights.json: ", "4097", "4096"}},
    {"LightsProbeInsideSphere",
     kBake + "--lights {g}/probe_inside.json",
     2,
     {"probe_inside.json: ", "lights[0]", "inside the sphere"}},
    {"LightsMissingFile",
     kOcc + "--lights {c}/no_such_lights.json",
     2,
     {"no_such_lights.json: ", "no such file"}},

    // sh.json: syntax, types and ranges of order, coefficients, lights and probe.
    {"ShMalformed",
     "sh eval {c}/sh_malformed.json --dirs {c}/valid_dirs.txt",
     2,
     {"sh_malformed.json: ", "line 3", "malformed JSON"}},
    {"ShFractionalOrder",
     "sh eval {c}/sh_fractional_order.json --dirs {c}/valid_dirs.txt",
     2,
     {"sh_fractional_order.json: ", "'order'", "integer"}},
    {"ShOrderTooHigh",
     kOcc + "--sh {c}/sh_order_too_high.json",
     2,
     {"sh_order_too_high.json: ", "'order'"}},
    {"ShWrongCount",
     "sh eval {c}/sh_wrong_count.json --dirs {c}/valid_dirs.txt",
     2,
     {"sh_wrong_count.json: ", "'coefficients'", "4 [r, g, b]"}},
    {"ShMistypedCoefficient",
     kRender + "--sh {c}/sh_mistyped_coefficient.json",
     2,
     {"sh_mistyped_coefficient.json: ", "coefficients[0]"}},
    {"ShOverflowCoefficient",
     "sh eval {c}/sh_overflow_coefficient.json --dirs {c}/valid_dirs.txt",
     2,
     {"sh_overflow_coefficient.json: ", "line 1", "1e999"}},
    {"ShWrongFormat",
     "sh eval {c}/sh_wrong_format.json --dirs {c}/valid_dirs.txt",
     2,
     {"sh_wrong_format.json: ", "'format'"}},
    {"ShBadLight",
     "sh eval {c}/sh_bad_light.json --dirs {c}/valid_dirs.txt",
     2,
     {"sh_bad_light.json: ", "lights[0].angular_radius_deg", "line 4"}},
    {"ShBadProbe",
     kOcc + "--sh {c}/sh_bad_probe.json",
     2,
     {"sh_bad_probe.json: ", "probe_position"}},

    // Direction files of sh eval.
    {"DirsTwoNumbers",
     kEval + "{c}/dirs_two_numbers.txt",
     2,
     {"dirs_two_numbers.txt: ", "line 2", "three numbers"}},
    {"DirsZero",
     kEval + "{c}/dirs_zero.txt",
     2,
     {"dirs_zero.txt: ", "line 2", "non-zero direction"}},
    {"DirsNan", kEval + "{c}/dirs_nan.txt", 2, {"dirs_nan.txt: ", "line 2"}},
    {"DirsOverflow", kEval + "{c}/dirs_overflow.txt", 2, {"dirs_overflow.txt: ", "line 2"}},
    {"DirsMissing", kEval + "{c}/no_such_dirs.txt", 2, {"no_such_dirs.txt: ", "no such file"}},

    // Command-line ranges (usage errors, exit 1), checked before any input is read.
    {"OcclusionDirsZero", kOcc + "--dirs 0", 1, {"--dirs"}},
    {"OcclusionDirsNegative", kOcc + "--dirs -4", 1, {"--dirs"}},
    {"OcclusionOrderNegative", kOcc + "--order -3", 1, {"--order"}},
    {"OcclusionOrderTooHigh", kOcc + "--order 9", 1, {"--order"}},
    {"OcclusionRaysZero", kOcc + "--rays 0", 1, {"--rays"}},
    {"OcclusionLodNan", kOcc + "--lod nan", 1, {"--lod"}},
    {"OcclusionAlbedoNegative", kOcc + "--albedo -0.1", 1, {"--albedo"}},
    {"OcclusionFrameNegative", kOcc + "--frame -1", 1, {"--frame"}},
    {"OcclusionTreeUnknown", kOcc + "--tree oak", 1, {"--tree", "oak"}},
    {"OcclusionModeUnknown", kOcc + "--mode shiny", 1, {"--mode", "shiny"}},
    {"OcclusionEnvAndSh",
     kOcc + "--env " + kFurnace + " --sh {c}/valid_sh.json",
     1,
     {"--env", "not both"}},
    {"OcclusionNoOut", "occlusion --scene torus", 1, {"--out"}},
    {"RenderDirsZero", kRender + "--dirs 0", 1, {"--dirs"}},
    {"RenderLodTooLarge", kRender + "--lod 5", 1, {"--lod"}},
    {"RenderExposureHuge", kRender + "--exposure 100", 1, {"--exposure"}},
    {"RenderSizeTooWide", "render --scene torus --size 99999x2 -o {o}/r.png", 1, {"--size"}},
    {"RenderSizeTooManyPixels",
     "render --scene torus --size 16384x16384 -o {o}/r.png",
     1,
     {"--size", "268435456 pixels", "GiB", "limit"}},
    {"RenderSizeZero", "render --scene torus --size 0x0 -o {o}/r.png", 1, {"--size"}},
    {"RenderUnknownOption", kRender + "--frobnicate", 1, {"--frobnicate"}},
    {"BakeOrderTooHigh", "bake " + kFurnace + " --order 33 -o {o}/b", 1, {"--order", "33"}},
    {"BakeNormalsZero", "bake " + kFurnace + " --normals 0 -o {o}/b", 1, {"--normals"}},
    {"BakeExtractNegative",
     "bake " + kFurnace + " --extract-lights -1 -o {o}/b",
     1,
     {"--extract-lights"}},
    {"BakeExtractTooMany",
     "bake " + kFurnace + " --extract-lights 17 -o {o}/b",
     1,
     {"--extract-lights"}},
    {"BakeSizeTooLarge", "bake " + kFurnace + " --size 5000 -o {o}/b", 1, {"--size", "5000"}},
    {"BakeFormatUnknown",
     "bake " + kFurnace + " --format sphere -o {o}/b",
     1,
     {"--format", "sphere"}},
    {"BakeToleranceZero", "bake " + kFurnace + " --tolerance 0 -o {o}/b", 1, {"--tolerance"}},
    {"BakeOutIsAFile", "bake " + kFurnace + " -o {c}/valid_sh.json", 1, {"--out", "not a folder"}},
    {"ShUnknownSubcommand", "sh frobnicate", 1, {"frobnicate"}},
    {"EvalLightsWithoutExact",
     kEval + "{c}/valid_dirs.txt --lights {c}/valid_lights.json",
     1,
     {"--lights"}},

    // Outputs that cannot be written (exit 3): a folder that is a file, a folder the
    // kernel refuses files in (works as root too), a target that is a folder.
    {"OutputFolderIsAFile",
     kRender.substr(0, kRender.find(" -o")) + " -o {c}/valid_sh.json/r.png",
     3,
     {"valid_sh.json/r.png", "does not exist"}},
    {"OutputFolderUnwritableRender",
     "render --scene torus --size 8x8 -o /proc/envlight-test.png",
     3,
     {"/proc/envlight-test.png: "}},
    {"OutputFolderUnwritableOcclusion",
     "occlusion --scene torus -o /proc/envlight-test.json",
     3,
     {"/proc/envlight-test.json: "}},
    {"OutputFolderUnwritableBake",
     "bake " + kFurnace + " --size 4 -o /proc/envlight-test",
     3,
     {"/proc/envlight-test: "}},
    {"OutputIsAFolder", "occlusion --scene torus -o {o}", 3, {"o.OutputIsAFolder"}},
};

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, FailsWithTheRightCodeAndMessageAndLeavesNothing) {
  const BadInput& c = GetParam();
  // Each case is its own process under CTest (-j): its own generated inputs and output
  // folder, so parallel cases never share a file.
  const fs::path scratch = scratchDir(), generated = scratch / "in",
                 out = scratch / (std::string("o.") + c.name);
  fs::create_directories(generated);
  fs::create_directories(out);
  writeGeneratedInputs(generated);
  const std::string args = expand(c.args, generated, out);
  const CliRun r = runCli(args);
  EXPECT_EQ(r.exitCode, c.exitCode) << args << "\n" << r.output;
  EXPECT_NE(r.output.find("envlight: error: "), std::string::npos) << args << "\n" << r.output;
  for (const std::string& m : c.messages) {
    EXPECT_NE(r.output.find(expand(m, generated, out)), std::string::npos)
        << "missing '" << m << "' in:\n"
        << r.output;
  }
  EXPECT_EQ(filesIn(out), std::vector<std::string>{}) << args;
  // Nothing may appear beside the inputs either (a temporary written next to an input).
  for (const fs::path& dir : {fs::path(ENVLIGHT_BAD_INPUT_CORPUS), generated}) {
    for (const std::string& name : filesIn(dir))
      EXPECT_EQ(name.find(".envlight-tmp"), std::string::npos) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputTest, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<BadInput>& param) {
                           return param.param.name;
                         });

}  // namespace
}  // namespace envlight::test

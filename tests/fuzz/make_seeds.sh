#!/usr/bin/env bash
# Writes the binary seeds of tests/fuzz/corpus: tiny images drawn with OpenCV
# (image_decode/) and request protos encoded from the text formats below with protoc
# (proto_convert/). The text seeds of the other corpora are written by hand.
# Re-run after a proto change:  tests/fuzz/make_seeds.sh
set -euo pipefail
cd "$(dirname "$0")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# --- image_decode: an 8x6 image with a red and a blue block, as PNG, JPEG and grey PNG,
# plus variants that must be rejected (truncated, a header claiming 100000 x 100000).
cat > "$tmp/draw.cc" <<'CC'
#include <fstream>
#include <string>
#include <vector>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
static void Write(const std::string& path, const std::vector<uchar>& b, size_t n) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), n);
}
int main(int, char** argv) {
  const std::string dir = argv[1];
  cv::Mat img(6, 8, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::rectangle(img, cv::Rect(1, 1, 3, 3), cv::Scalar(0, 0, 255), cv::FILLED);
  cv::rectangle(img, cv::Rect(5, 2, 2, 3), cv::Scalar(255, 0, 0), cv::FILLED);
  std::vector<uchar> png, jpg, grey;
  cv::imencode(".png", img, png);
  cv::imencode(".jpg", img, jpg, {cv::IMWRITE_JPEG_QUALITY, 50});
  cv::Mat g;
  cv::cvtColor(img, g, cv::COLOR_BGR2GRAY);
  cv::imencode(".png", g, grey);
  Write(dir + "/tiny.png", png, png.size());
  Write(dir + "/tiny.jpg", jpg, jpg.size());
  Write(dir + "/grey.png", grey, grey.size());
  Write(dir + "/truncated.png", png, png.size() / 2);
  Write(dir + "/truncated.jpg", jpg, jpg.size() / 2);
  std::vector<uchar> big = png;  // IHDR width and height at bytes 16..23.
  for (int i : {16, 20}) { big[i] = 0; big[i + 1] = 1; big[i + 2] = 0x86; big[i + 3] = 0xa0; }
  Write(dir + "/huge_header.png", big, big.size());
  return 0;
}
CC
g++ -std=c++17 -O0 -o "$tmp/draw" "$tmp/draw.cc" $(pkg-config --cflags --libs opencv4)
mkdir -p corpus/image_decode
"$tmp/draw" corpus/image_decode

# --- proto_convert: GroundRequest, AskRequest and InterpretRequest as the session sends them.
mkdir -p corpus/proto_convert
encode() {  # encode MESSAGE FILE < text proto
  protoc -I ../../proto --encode="ttr.v1.$1" ttr/v1/grounding.proto ttr/v1/dialogue.proto \
    > "corpus/proto_convert/$2"
}
encode GroundRequest ground.pb <<'PB'
argument { text: "the red cup" object_head: "cup" attributes { text: "red" kind: ATTRIBUTE_KIND_COLOUR }
  tokens { text: "the" semantic_class: SEMANTIC_CLASS_OTHER } tokens { text: "red" semantic_class: SEMANTIC_CLASS_ATTRIBUTE }
  tokens { text: "cup" semantic_class: SEMANTIC_CLASS_OBJECT }
  class_vectors { semantic_class: SEMANTIC_CLASS_OBJECT values: [0.5, -0.25, 1] } }
regions { region { box { x: 10 y: 20 w: 50 h: 60 } caption: "a red cup" score: 1.5 }
  caption { text: "a red cup" object_head: "cup" attributes { text: "red" kind: ATTRIBUTE_KIND_COLOUR } } }
regions { region { box { x: 200 y: 20 w: 50 h: 60 } caption: "a white mug" score: -0.5 }
  caption { text: "a white mug" object_head: "mug" } }
variant: "ttr"
image_size { width: 640 height: 480 }
PB
encode GroundRequest ground_bad_box.pb <<'PB'
argument { text: "cup" }
regions { region { box { x: 1 y: 1 w: -5 h: nan } caption: "" } }
variant: "meteor"
PB
encode AskRequest ask_aa.pb <<'PB'
state: AMBIGUITY_STATE_AA
argument { text: "the cup" object_head: "cup" }
candidates { box { x: 20 y: 200 w: 50 h: 60 } caption: "a red cup" object_head: "cup"
  attributes { text: "red" kind: ATTRIBUTE_KIND_COLOUR } region_indices: 0 matches_argument: true }
candidates { box { x: 250 y: 200 w: 50 h: 60 } caption: "a white cup" object_head: "cup"
  region_indices: 1 matches_argument: true }
task: TASK_TYPE_BRINGING
task_text: "bring me the cup"
seed: 7
image_size { width: 640 height: 480 }
scene_regions { box { x: 20 y: 200 w: 50 h: 60 } caption: "a red cup" }
scene_regions { box { x: 250 y: 200 w: 50 h: 60 } caption: "a white cup" }
scene_regions { box { x: 300 y: 150 w: 200 h: 120 } caption: "a silver laptop" }
PB
encode AskRequest ask_nq.pb <<'PB'
state: AMBIGUITY_STATE_NQ
argument { text: "the mug" }
candidates { box { x: 1 y: 2 w: 3 h: 4 } caption: "a mug" }
task: TASK_TYPE_TAKING
attempt: 1
PB
encode AskRequest ask_nf.pb <<'PB'
state: AMBIGUITY_STATE_NF
argument { text: "the unicorn" }
PB
encode InterpretRequest interpret_choice.pb <<'PB'
answer: "the one next to the laptop"
question { text: "Which cup, the red cup or the white cup?" expected_answer: ANSWER_KIND_CHOICE
  options { candidate_index: 0 label: "red cup" } options { candidate_index: 1 label: "white cup" }
  state: AMBIGUITY_STATE_AA }
candidates { box { x: 20 y: 200 w: 50 h: 60 } caption: "a red cup" object_head: "cup" region_indices: 0 }
candidates { box { x: 250 y: 200 w: 50 h: 60 } caption: "a white cup" object_head: "cup" region_indices: 1 }
argument { text: "the cup" }
image_size { width: 640 height: 480 }
scene_regions { box { x: 20 y: 200 w: 50 h: 60 } caption: "a red cup" }
scene_regions { box { x: 250 y: 200 w: 50 h: 60 } caption: "a white cup" }
scene_regions { box { x: 300 y: 150 w: 200 h: 120 } caption: "a silver laptop" }
PB
encode InterpretRequest interpret_yes_no.pb <<'PB'
answer: "yes please"
question { text: "Do you mean the white mug?" expected_answer: ANSWER_KIND_YES_NO
  options { candidate_index: 0 label: "white mug" } state: AMBIGUITY_STATE_IMA }
candidates { box { x: 100 y: 200 w: 50 h: 60 } caption: "a white mug" }
argument { text: "the mug" }
annotated_answer { text: "yes please" tokens { text: "yes" } tokens { text: "please" } }
PB
encode InterpretRequest interpret_bad_index.pb <<'PB'
answer: "the second"
question { expected_answer: ANSWER_KIND_CHOICE options { candidate_index: 5 } options { candidate_index: -1 } }
candidates { box { x: 0 y: 0 w: 1 h: 1 } }
PB
echo "make_seeds: wrote $(ls corpus/image_decode | wc -l) image and $(ls corpus/proto_convert | wc -l) proto seeds"

// The 80 COCO classes in the standard detector order, with everyday names ("tv",
// "couch", "dining table", "cell phone") and a rough usual size used for size words.
// Constant data; thread-safe.
#ifndef TTR_SERVICES_CAPTIONING_COCO_CLASSES_H_
#define TTR_SERVICES_CAPTIONING_COCO_CLASSES_H_

#include <string>

namespace captioning {

inline constexpr int kNumCocoClasses = 80;

// How big an object of the class usually looks in a room-scale photo.
enum class UsualSize { kSmall, kMedium, kLarge };

// How an object of the class can hold others for "on the <landmark>".
enum class Support { kNone, kSurface, kRideable };

struct CocoClass {
  const char* name;  // Everyday name, e.g. "dining table".
  UsualSize usual_size;
  Support support;
  bool describe_colour;  // False when pixels say little about the class's colour (person).
};

// REQUIRES: 0 <= id < kNumCocoClasses.
const CocoClass& CocoClassAt(int id);

// The id of the class with everyday name `name` ("dining table"), or -1.
int CocoClassId(const std::string& name);

}  // namespace captioning

#endif  // TTR_SERVICES_CAPTIONING_COCO_CLASSES_H_

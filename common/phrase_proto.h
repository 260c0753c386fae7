// Conversions between common/phrase.h domain types and ttr.v1 protos.
#ifndef TTR_COMMON_PHRASE_PROTO_H_
#define TTR_COMMON_PHRASE_PROTO_H_

#include "common/phrase.h"
#include "ttr/v1/common.pb.h"

namespace common {

ttr::v1::SemanticClass ToProto(SemanticClass c);
SemanticClass FromProto(ttr::v1::SemanticClass c);  // UNSPECIFIED -> kOther.
ttr::v1::AttributeKind ToProto(AttributeKind k);
AttributeKind FromProto(ttr::v1::AttributeKind k);
void ToProto(const AnnotatedPhrase& phrase, ttr::v1::AnnotatedPhrase* out);
AnnotatedPhrase FromProto(const ttr::v1::AnnotatedPhrase& proto);

}  // namespace common

#endif  // TTR_COMMON_PHRASE_PROTO_H_

// Per-call protobuf arenas for callback-API handlers. A turn's messages hold
// thousands of small sub-messages (tokens, attributes, class vectors); parsing
// them into an arena is bump allocation and freeing them is one release of the
// arena's blocks, instead of one malloc and one free per object.
//
//   class GroundingServiceImpl : public ttr::v1::GroundingService::CallbackService {
//     GroundingServiceImpl() { SetMessageAllocatorFor_Ground(&ground_allocator_); }
//     common::ArenaMessageAllocator<ttr::v1::GroundRequest, ttr::v1::GroundResponse>
//         ground_allocator_;
//   };
//
// Thread-safe: AllocateMessages keeps no shared state.
#ifndef TTR_COMMON_ARENA_ALLOCATOR_H_
#define TTR_COMMON_ARENA_ALLOCATOR_H_

#include <cstddef>

#include "google/protobuf/arena.h"
#include "grpcpp/support/message_allocator.h"

namespace common {

// Arena options for one RPC or one turn: blocks start at 4 KiB and grow to
// 256 KiB, so a 60-region scene with class vectors takes a handful of blocks.
inline google::protobuf::ArenaOptions TurnArenaOptions() {
  google::protobuf::ArenaOptions options;
  options.start_block_size = 4096;
  options.max_block_size = 256 * 1024;
  return options;
}

template <typename Request, typename Response>
class ArenaMessageAllocator final : public grpc::MessageAllocator<Request, Response> {
 public:
  grpc::MessageHolder<Request, Response>* AllocateMessages() override { return new Holder; }

 private:
  class Holder final : public grpc::MessageHolder<Request, Response> {
   public:
    Holder() : arena_(TurnArenaOptions()) {
      this->set_request(google::protobuf::Arena::CreateMessage<Request>(&arena_));
      this->set_response(google::protobuf::Arena::CreateMessage<Response>(&arena_));
    }
    void Release() override { delete this; }

   private:
    google::protobuf::Arena arena_;
  };
};

}  // namespace common

#endif  // TTR_COMMON_ARENA_ALLOCATOR_H_

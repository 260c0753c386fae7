#include "clients/grpc_tools.h"

#include <thread>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>
#include <google/protobuf/descriptor_database.h>
#include <google/protobuf/dynamic_message.h>
#include <google/protobuf/util/json_util.h>
#include <grpcpp/generic/generic_stub.h>

#include "absl/synchronization/notification.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/grpc_status.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "grpc/reflection/v1alpha/reflection.grpc.pb.h"

namespace clients {
namespace {

namespace refl = grpc::reflection::v1alpha;

absl::StatusOr<refl::ServerReflectionResponse> ReflectOnce(grpc::Channel& channel,
                                                           const refl::ServerReflectionRequest& req,
                                                           absl::Duration timeout) {
  auto stub = refl::ServerReflection::NewStub(
      std::shared_ptr<grpc::Channel>(&channel, [](grpc::Channel*) {}));
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + timeout));
  auto stream = stub->ServerReflectionInfo(&context);
  refl::ServerReflectionResponse response;
  if (!stream->Write(req) || !stream->Read(&response)) {
    stream->WritesDone();
    return common::FromGrpcStatus(stream->Finish());
  }
  stream->WritesDone();
  grpc::Status status = stream->Finish();
  if (!status.ok()) return common::FromGrpcStatus(status);
  if (response.has_error_response()) {
    return absl::Status(static_cast<absl::StatusCode>(response.error_response().error_code()),
                        response.error_response().error_message());
  }
  return response;
}

}  // namespace

std::shared_ptr<grpc::Channel> InsecureChannel(const std::string& address) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(64 << 20);
  args.SetMaxSendMessageSize(64 << 20);
  return grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args);
}

absl::StatusOr<std::string> CheckHealth(grpc::Channel& channel, const std::string& service,
                                        absl::Duration timeout) {
  auto stub = grpc::health::v1::Health::NewStub(
      std::shared_ptr<grpc::Channel>(&channel, [](grpc::Channel*) {}));
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + timeout));
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  grpc::health::v1::HealthCheckResponse response;
  grpc::Status status = stub->Check(&context, request, &response);
  if (!status.ok()) return common::FromGrpcStatus(status);
  return grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status());
}

absl::Status WaitUntilServing(grpc::Channel& channel, const std::vector<std::string>& services,
                              absl::Duration timeout) {
  const absl::Time deadline = absl::Now() + timeout;
  std::string last = "no answer";
  while (absl::Now() < deadline) {
    bool all = true;
    for (const std::string& name : services) {
      absl::StatusOr<std::string> s = CheckHealth(channel, name, absl::Milliseconds(500));
      if (!s.ok() || *s != "SERVING") {
        all = false;
        last = absl::StrCat(name, ": ", s.ok() ? *s : s.status().ToString());
        break;
      }
    }
    if (all) return absl::OkStatus();
    channel.WaitForConnected(absl::ToChronoTime(absl::Now() + absl::Milliseconds(100)));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return absl::DeadlineExceededError(
      absl::StrCat("not SERVING after ", absl::FormatDuration(timeout), " (", last, ")"));
}

absl::StatusOr<std::vector<std::string>> ListServicesByReflection(grpc::Channel& channel,
                                                                  absl::Duration timeout) {
  refl::ServerReflectionRequest request;
  request.set_list_services("*");
  absl::StatusOr<refl::ServerReflectionResponse> response = ReflectOnce(channel, request, timeout);
  if (!response.ok()) return response.status();
  std::vector<std::string> names;
  for (const auto& s : response->list_services_response().service()) names.push_back(s.name());
  return names;
}

absl::StatusOr<std::vector<std::string>> ListMethodsByReflection(grpc::Channel& channel,
                                                                 const std::string& service,
                                                                 absl::Duration timeout) {
  refl::ServerReflectionRequest request;
  request.set_file_containing_symbol(service);
  absl::StatusOr<refl::ServerReflectionResponse> response = ReflectOnce(channel, request, timeout);
  if (!response.ok()) return response.status();
  for (const std::string& bytes : response->file_descriptor_response().file_descriptor_proto()) {
    google::protobuf::FileDescriptorProto file;
    if (!file.ParseFromString(bytes)) continue;
    for (const auto& s : file.service()) {
      if (absl::StrCat(file.package(), ".", s.name()) != service) continue;
      std::vector<std::string> methods;
      for (const auto& m : s.method()) methods.push_back(m.name());
      return methods;
    }
  }
  return absl::NotFoundError(absl::StrCat("reflection has no service ", service));
}

absl::StatusOr<std::string> CallByReflection(grpc::Channel& channel,
                                             const std::string& full_method,
                                             const std::string& request_json,
                                             absl::Duration timeout) {
  std::string name = full_method;
  if (!name.empty() && name[0] == '/') name = name.substr(1);
  const size_t slash = name.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == name.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("method: '", full_method, "' is not SERVICE/METHOD"));
  }
  const std::string service_name = name.substr(0, slash);
  const std::string method_name = name.substr(slash + 1);

  refl::ServerReflectionRequest request;
  request.set_file_containing_symbol(service_name);
  absl::StatusOr<refl::ServerReflectionResponse> reflected = ReflectOnce(channel, request, timeout);
  if (!reflected.ok()) return reflected.status();
  // The response holds the file and its dependencies; a database orders them.
  google::protobuf::SimpleDescriptorDatabase database;
  for (const std::string& bytes : reflected->file_descriptor_response().file_descriptor_proto()) {
    google::protobuf::FileDescriptorProto file;
    if (file.ParseFromString(bytes)) database.Add(file);
  }
  google::protobuf::DescriptorPool pool(&database);
  const google::protobuf::ServiceDescriptor* service = pool.FindServiceByName(service_name);
  if (service == nullptr) {
    return absl::NotFoundError(absl::StrCat("reflection has no service ", service_name));
  }
  const google::protobuf::MethodDescriptor* method = service->FindMethodByName(method_name);
  if (method == nullptr) {
    return absl::NotFoundError(absl::StrCat(service_name, " has no method ", method_name));
  }
  if (method->client_streaming() || method->server_streaming()) {
    return absl::InvalidArgumentError(absl::StrCat("method: ", name, " is streaming; only unary"));
  }
  google::protobuf::DynamicMessageFactory factory(&pool);
  std::unique_ptr<google::protobuf::Message> input(
      factory.GetPrototype(method->input_type())->New());
  std::unique_ptr<google::protobuf::Message> output(
      factory.GetPrototype(method->output_type())->New());
  google::protobuf::util::Status parsed = google::protobuf::util::JsonStringToMessage(
      request_json.empty() ? "{}" : request_json, input.get());
  if (!parsed.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("request JSON for ", method->input_type()->full_name(),
                                                   ": ", std::string(parsed.message())));
  }
  std::string wire;
  input->SerializeToString(&wire);
  grpc::Slice slice(wire);
  grpc::ByteBuffer request_buffer(&slice, 1);
  grpc::ByteBuffer response_buffer;
  grpc::GenericStub stub(std::shared_ptr<grpc::Channel>(&channel, [](grpc::Channel*) {}));
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + timeout));
  absl::Notification done;
  grpc::Status status;
  stub.UnaryCall(&context, absl::StrCat("/", name), grpc::StubOptions(), &request_buffer,
                 &response_buffer, [&](grpc::Status s) {
                   status = std::move(s);
                   done.Notify();
                 });
  done.WaitForNotification();
  if (!status.ok()) return common::FromGrpcStatus(status);
  std::vector<grpc::Slice> slices;
  if (!response_buffer.Dump(&slices).ok()) return absl::InternalError("cannot read the response");
  std::string bytes;
  for (const grpc::Slice& s : slices) bytes.append(reinterpret_cast<const char*>(s.begin()), s.size());
  if (!output->ParseFromString(bytes)) {
    return absl::InternalError(absl::StrCat("response is not a ", method->output_type()->full_name()));
  }
  std::string json;
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = false;
  google::protobuf::util::MessageToJsonString(*output, &json, options);
  return json;
}

}  // namespace clients

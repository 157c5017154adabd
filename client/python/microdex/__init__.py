"""microdex: the Python client of microdex-server (the gRPC API microdex.v1).

    import microdex
    client = microdex.Client("127.0.0.1:50051")
    plan = client.plan(builtin="polygon", rotate=206)
    print(microdex.status_name(plan), plan.cost_um)

Installed by the build's install step (scripts/install.sh) where Debian's python3
finds it; needs Debian's python3-grpcio and python3-protobuf. The generated stubs are
microdex.v1.microdex_pb2 (messages) and microdex.v1.microdex_pb2_grpc (services).
Field names and units are those of the plan JSON (docs/formats.md).
"""

from microdex.client import (Client, PlanRejected, action_name, make_shape, object_ref,
                             status_name)

__all__ = ["Client", "PlanRejected", "action_name", "make_shape", "object_ref", "status_name"]

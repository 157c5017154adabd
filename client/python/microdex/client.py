"""The client of microdex.v1.Planner: one channel, the bearer token on every call."""

import grpc

from microdex.v1 import microdex_pb2 as pb
from microdex.v1 import microdex_pb2_grpc as pb_grpc

# The standard health protocol, spoken without generated stubs: the request is an
# empty HealthCheckRequest{service}, the reply's field 1 is the status.
_HEALTH_CHECK = "/grpc.health.v1.Health/Check"
_SERVING = 1


def _encode_health_request(service):
    data = service.encode()
    return (b"\x0a" + bytes([len(data)]) + data) if data else b""


def _decode_health_status(data):
    return data[1] if len(data) >= 2 and data[0] == 0x08 else 0


class PlanRejected(ValueError):
    """The server refused a request as invalid (INVALID_ARGUMENT): the message names the
    bad value, as the command line's does."""


class Client:
    """One channel to a microdex-server at `address` ("127.0.0.1:50051"); `token` is a
    bearer token, `ca_file` the CA certificate of a TLS server."""

    def __init__(self, address, token=None, ca_file=None):
        if ca_file:
            with open(ca_file, "rb") as f:
                credentials = grpc.ssl_channel_credentials(root_certificates=f.read())
            self.channel = grpc.secure_channel(address, credentials)
        else:
            self.channel = grpc.insecure_channel(address)
        self.stub = pb_grpc.PlannerStub(self.channel)
        self.metadata = [("authorization", "Bearer " + token)] if token else []

    def serving(self, service="", timeout=2.0):
        """True when the health service answers SERVING within `timeout` seconds."""
        check = self.channel.unary_unary(
            _HEALTH_CHECK,
            request_serializer=_encode_health_request,
            response_deserializer=_decode_health_status)
        try:
            return check(service, timeout=timeout) == _SERVING
        except grpc.RpcError:
            return False

    def server_info(self):
        """The server's ServerInfo: model version, built-in objects, limits."""
        return self.stub.GetServerInfo(pb.ServerInfoRequest(), metadata=self.metadata)

    def plan(self, builtin=None, shape=None, object_id=None, rotate=None, params=None,
             timeout=None):
        """Plans a rotation of `rotate` degrees (counter-clockwise positive; default: the
        built-in object's scenario, else 90) and returns the Plan: .status (see
        status_name), .cost_um, .steps, ... as in the plan JSON (docs/formats.md).
        `params` holds configuration keys ({"mu": 0.3, "pull_off_uN": 0}).
        Raises PlanRejected for invalid input, grpc.RpcError for other failures."""
        return self.plan_reply(builtin, shape, object_id, rotate, params, timeout).plan

    def plan_reply(self, builtin=None, shape=None, object_id=None, rotate=None, params=None,
                   timeout=None):
        """As plan(), but the whole PlanReply: .plan, .map_key and .cache_tier (how the
        server had the maps: memory, disk, shared, computed or coalesced)."""
        request = pb.PlanRequest(object=object_ref(builtin, shape, object_id),
                                 params=pb.Params(**(params or {})))
        if rotate is not None:
            request.rotation_deg = rotate
        try:
            return self.stub.Plan(request, metadata=self.metadata, timeout=timeout)
        except grpc.RpcError as error:
            if error.code() == grpc.StatusCode.INVALID_ARGUMENT:
                raise PlanRejected(error.details()) from error
            raise

    def compute_maps(self, builtin=None, shape=None, object_id=None, params=None,
                     progress=None, timeout=None):
        """Computes (or fetches) the maps; `progress(fraction)` sees the progress. Returns
        the MapsSummary (sizes of M_k, D_k, I_k)."""
        request = pb.MapsRequest(object=object_ref(builtin, shape, object_id),
                                 params=pb.Params(**(params or {})))
        summary = None
        for event in self.stub.ComputeMaps(request, metadata=self.metadata, timeout=timeout):
            if event.HasField("progress") and progress:
                progress(event.progress.fraction_done)
            if event.HasField("summary"):
                summary = event.summary
        return summary

    def register(self, name, kind, points_um):
        """Registers an object ("polygon" or "curve", [(x, y), ...] in um); returns its id."""
        reply = self.stub.RegisterObject(
            pb.RegisterObjectRequest(shape=make_shape(name, kind, points_um)),
            metadata=self.metadata)
        return reply.object_id


def make_shape(name, kind, points_um):
    """The ObjectShape of an outline: `kind` "polygon" or "curve", points in um."""
    kinds = {"polygon": pb.CONTOUR_KIND_POLYGON, "curve": pb.CONTOUR_KIND_CURVE}
    return pb.ObjectShape(name=name, kind=kinds[kind],
                          points_um=[pb.Point(x_um=x, y_um=y) for x, y in points_um])


def object_ref(builtin=None, shape=None, object_id=None):
    """The ObjectRef of a built-in name, an ObjectShape or a registered id."""
    if builtin is not None:
        return pb.ObjectRef(builtin=builtin)
    if shape is not None:
        return pb.ObjectRef(shape=shape)
    return pb.ObjectRef(object_id=object_id)


def status_name(plan):
    """The status of a Plan (or of a PlanReply) as the plan JSON spells it: found,
    no_path, invalid_start, timeout or cancelled."""
    if isinstance(plan, pb.PlanReply):
        plan = plan.plan
    return pb.PlanStatus.Name(plan.status).replace("PLAN_STATUS_", "").lower()


def action_name(step):
    """The action of a plan step: start, roll, add or remove."""
    return pb.StepAction.Name(step.action).replace("STEP_ACTION_", "").lower()

// Compiled with the types openapi-typescript generates from openapi.yaml (tools/openapi/check.sh
// typescript): the names a TypeScript client relies on exist and have the documented shape.
import type { components, operations, paths } from "./rollres";

type Schemas = components["schemas"];

const problem: Schemas["Problem"] = {
  type: "https://rollres.dev/problems/invalid-case",
  title: "The case is invalid",
  status: 422,
  detail: "one field is wrong",
  errors: [{ pointer: "/vehicle/reference_diameter_m", detail: "must be > 0" }],
};
const state: Schemas["Job"]["state"] = "running";
type MotionBody = NonNullable<paths["/v1/motion"]["post"]["requestBody"]>["content"]["application/json"];
type MotionOk = operations["motion"]["responses"]["200"]["content"]["application/json"];
const vehicleOf = (r: MotionBody): Schemas["Vehicle"] | Schemas["VehicleUs"] => r.vehicle;
// The US customary twin: its own spellings, and "units": "us" required.
const usUnits: Schemas["MotionRequestUs"]["units"] = "us";
const diameterIn = (v: Schemas["VehicleUs"]): number => v.reference_diameter_in;
const provenanceOf = (r: MotionOk): Schemas["Provenance"] | undefined => r.provenance;
type JobResult = operations["getJobResult"]["responses"]["200"]["content"]["application/json"];
const contours = (r: JobResult): r is Schemas["ContoursResult"] => "contours" in r;

export { problem, state, vehicleOf, usUnits, diameterIn, provenanceOf, contours };

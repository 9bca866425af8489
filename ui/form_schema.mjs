// Build step: reads openapi.yaml and writes the form description of every analysis's request
// (SI and US, with every $ref and allOf resolved) as JSON, for the /ui page's form view: each field's type,
// default, bounds, enum and description. Units are the field names' suffixes (the page
// reads them); arrays and alternatives (oneOf) are left to the JSON view.
//   node form_schema.mjs openapi.yaml OUT.json [NODE_MODULES]
import { readFileSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { join, resolve } from "node:path";

// The yaml package from the node_modules given (the build tree's npm ci), else the usual lookup.
const modules = process.argv[4];
const { parse } = createRequire(modules ? join(resolve(modules), "..", "x.js") : import.meta.url)("yaml");

const [, , source, out] = process.argv;
const spec = parse(readFileSync(source, "utf8"));
const schemas = spec.components.schemas;
const KEEP = ["type", "description", "default", "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum", "enum"];

function deref(s) {
  let seen = 0;
  while (s && s.$ref && seen++ < 20) {
    const { $ref, ...rest } = s;
    s = { ...schemas[$ref.split("/").pop()], ...rest };
  }
  if (s && Array.isArray(s.allOf)) {
    const merged = { ...s, allOf: undefined, properties: { ...(s.properties || {}) } };
    for (const part of s.allOf.map(deref)) {
      Object.assign(merged.properties, part.properties || {});
      for (const k of KEEP) if (merged[k] === undefined && part[k] !== undefined) merged[k] = part[k];
    }
    s = merged;
  }
  return s || {};
}

function describe(raw, depth) {
  const s = deref(raw);
  const node = {};
  for (const k of KEEP) if (s[k] !== undefined) node[k] = s[k];
  if (Array.isArray(node.type)) node.type = node.type.find((t) => t !== "null") || node.type[0];
  if (s.oneOf || s.anyOf) node.type = "json";
  if (node.type === undefined) node.type = s.properties ? "object" : "json";
  if (node.type === "object" && s.properties && depth < 5) {
    node.properties = {};
    for (const [name, sub] of Object.entries(s.properties)) node.properties[name] = describe(sub, depth + 1);
    if (s.required) node.required = s.required;
  } else if (node.type === "object" || node.type === "array") {
    node.type = "json";
  }
  return node;
}

// Each analysis's request (POST /v1/<path>, application/json): its SI schema and its US
// customary twin, the two alternatives of the body's anyOf. Their top-level parts (vehicle,
// trajectory, options, ...) are mostly shared, so each distinct part is written once:
//   {parts: [description...], requests: {"/v1/motion": [{vehicle: 3, ...}, {vehicle: 9, ...}]}}
const parts = [], index = new Map(), requests = {};
// The case's "units" is the switch between the two alternatives (each allows only its own).
const UNITS = { type: "string", enum: ["si", "us"], default: "si",
                description: "the unit system the case is written in: si, or us (US customary names and units)" };
function part(desc) {
  const key = JSON.stringify(desc);
  if (!index.has(key)) { index.set(key, parts.length); parts.push(desc); }
  return index.get(key);
}
for (const [path, item] of Object.entries(spec.paths)) {
  const body = item.post && item.post.requestBody && item.post.requestBody.content &&
               item.post.requestBody.content["application/json"];
  if (!body || !body.schema) continue;
  const alternatives = body.schema.anyOf || [body.schema];
  requests[path] = alternatives.map((alt) => {
    const d = describe(alt, 0), props = {};
    for (const [name, sub] of Object.entries(d.properties || {})) props[name] = part(name === "units" ? UNITS : sub);
    return props;
  });
}
writeFileSync(out, JSON.stringify({ parts, requests }));

// Build step: reads openapi.yaml and writes the form description of every analysis's request
// (SI and US, with every $ref and allOf resolved) as JSON, for the /ui page's form view: each field's type,
// default, bounds, enum and description. Units are the field names' suffixes (the page
// reads them). Columns (Series) and row tables are described for the form's tables, object
// alternatives (oneOf) each; 2-D tables and free-form members are left to the JSON view.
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

const SCALAR = new Set(["number", "integer", "string", "boolean"]);
// Tables the form edits: a column (an array of numbers, a Series) and rows (an array of
// objects; its scalar fields, and those of its objects as a stage's loaded/burnt_out, are the
// columns; other members stay in the JSON view).
function rowsOf(item) {
  return item.type === "object" && item.properties && Object.values(item.properties).some((p) =>
    SCALAR.has(p.type) || (p.type === "object" && Object.values(p.properties || {}).some((q) => SCALAR.has(q.type))));
}

function describeArray(s, node, depth) {
  const item = describe(s.items || {}, depth + 1);
  if (item.type === "number" || item.type === "integer" || rowsOf(item)) {
    node.items = item;
    if (s.minItems !== undefined) node.minItems = s.minItems;
    if (s.maxItems !== undefined) node.maxItems = s.maxItems;
  } else {
    node.type = "json";  // arrays of arrays (a 2-D table), free-form items
  }
}
// Alternatives (oneOf) of objects, or of an object and rows of them (an envelope's design: one
// variable, or a list of two), as the trajectory's table or generate: the page shows the one
// the value has (by its required members, or by being an array), or offers the choice.
const refName = (r) => (r && r.$ref ? r.$ref.split("/").pop() : "");
function describeAlternatives(s, node, depth) {
  const alts = (s.oneOf || s.anyOf).map((a) => ({
    name: refName(a) || (a.type === "array" && refName(a.items) ? refName(a.items) + " list" : ""), ...describe(a, depth) }));
  const formable = (a) => a.type === "object" || (a.type === "array" && a.items !== undefined && rowsOf(a.items));
  if (alts.every(formable)) { node.type = "oneOf"; node.alternatives = alts; } else node.type = "json";
}

function describe(raw, depth) {
  const s = deref(raw);
  const node = {};
  for (const k of KEEP) if (s[k] !== undefined) node[k] = s[k];
  if (Array.isArray(node.type)) node.type = node.type.find((t) => t !== "null") || node.type[0];
  if (s.oneOf || s.anyOf) {
    if (depth < 7) describeAlternatives(s, node, depth); else node.type = "json";
    return node;
  }
  if (node.type === undefined) node.type = s.properties ? "object" : "json";
  if (node.type === "object" && s.properties && depth < 7) {
    node.properties = {};
    for (const [name, sub] of Object.entries(s.properties)) node.properties[name] = describe(sub, depth + 1);
    if (s.required) node.required = s.required;
    // A 2-D table (Table2D: a grid of values against two axes) stays in the JSON view whole.
    if (Object.values(s.properties).some((sub) => deref(deref(sub).items).type === "array")) node.type = "json";
  } else if (node.type === "array" && depth < 7) {
    describeArray(s, node, depth);
  } else if (node.type === "object" || node.type === "array") {
    node.type = "json";
  }
  if (node.type === "json") { delete node.properties; delete node.required; }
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

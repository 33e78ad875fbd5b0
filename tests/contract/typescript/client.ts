// A client of aerod typed from openapi.yaml by openapi-typescript: a request
// literal and a reply read must compile (tests/contract/check_contract.sh
// generates ./aerod.d.ts beside a copy of this file and runs tsc --strict).
import type { components, paths } from "./aerod";

type Request = components["schemas"]["request"];
type Reply = paths["/v1/analyze"]["post"]["responses"]["200"]["content"]["application/json"];

const request: Request = {
  vehicle: {
    name: "Small three-fin model rocket",
    units: "mm",
    nose: { shape: "tangent_ogive", length: 70, diameter: 24 },
    body: [{ type: "tube", length: 230, diameter: 24 }],
    fin_sets: [{ count: 3, root_chord: 50, tip_chord: 30, span: 50, sweep_length: 20,
                 thickness: 2.4, position: 250, cross_section: "rounded" }],
    mass: { cg: 175, cg_burnout: 165, mass: 0.045, pitch_inertia: 0.0004 },
  },
  conditions: { mach: { from: 0.1, to: 0.5, step: 0.1 }, alpha_deg: [0, 2, 4] },
  include: ["summary", "at_mach"],
};

export function margin(reply: Reply): number | undefined {
  const cp03: number | undefined = reply.at_mach?.["0.3"]?.cp;
  void cp03;
  return reply.summary?.static_margin?.calibers;
}
export { request };

/**
 * "One curve, four forms" (docs/bases.md): the segment under u as Hermite [p0 p1 p′0 p′1], Bézier
 * [P0 P1 P2 P3], monomial [A B C D] and B-spline control points, each with the exact conversion
 * M_to⁻¹ · M_from from the active basis (the conversions between these bases are rational, so the
 * panel prints 1/3, not 0.333…). The rows are computed through the same exact matrix, as doubles.
 *
 * Allocation convention: fresh values every call; callers memoise by segment identity.
 */
import { type RatMat4, ratInvert4, ratMatMul, ratMatToNumbers } from '../../math/rational';
import { type BasisChoice, choiceExact, registeredChoice } from './basisChoice';
import { type Rows, rowsTimes } from './basisGeometry';
import { matrixTex, rowNameTex } from './basisTex';

/** The four forms, in the order the panel shows them. */
export const FORM_IDS = ['hermite', 'bezier', 'monomial', 'bspline'] as const;
/** One of the four forms. */
export type FormId = (typeof FORM_IDS)[number];

/** One form of the curve. */
export interface CurveForm {
  readonly id: FormId;
  readonly name: string;
  /** G's row names in this form's notation. */
  readonly rows: readonly [string, string, string, string];
  /** The same curve's rows in this form (world units). */
  readonly values: Rows;
  /** M_form⁻¹ · M_active, exact. */
  readonly conversion: RatMat4;
  /** G_form = C · G_active in TeX, C with its common factor outside. */
  readonly tex: string;
}

/** M_to⁻¹ · M_from exactly; null when `to` is singular. */
export function exactConversion(from: RatMat4, to: RatMat4): RatMat4 | null {
  const inv = ratInvert4(to);
  return inv ? ratMatMul(inv, from) : null;
}

const FORM_CHOICES: readonly BasisChoice[] = Object.freeze(FORM_IDS.map((id) => registeredChoice(id)));

/** The curve with rows `g` in the active basis, in each of the four forms (every form's M is invertible). */
export function curveForms(g: Rows, active: BasisChoice): CurveForm[] {
  const from = choiceExact(active);
  const activeRows = `\\begin{bmatrix} ${active.rows.map(rowNameTex).join(' \\\\ ')} \\end{bmatrix}`;
  return FORM_CHOICES.flatMap((form, i): CurveForm[] => {
    const id = FORM_IDS[i];
    const c = exactConversion(from, choiceExact(form));
    if (!c || !id) return [];
    const names = `\\begin{bmatrix} ${form.rows.map(rowNameTex).join(' \\\\ ')} \\end{bmatrix}`;
    return [
      {
        id,
        name: form.name,
        rows: form.rows,
        values: rowsTimes(ratMatToNumbers(c), g),
        conversion: c,
        tex: `${names} = ${matrixTex(c)} ${activeRows}`,
      },
    ];
  });
}

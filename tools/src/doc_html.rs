//! `documentation/index.html` of the FMU: variables, modes, conventions, paper reference.

use crate::rust_source::c_name;
use crate::table::group;
use kingpin::fmi::model_description::{guid, MODEL_IDENTIFIER, VERSION};
use kingpin::fmi::variables::{self, VarType};

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

pub fn index_html() -> String {
    index_html_with_figures(&[])
}

/// A figure shown inline in the page: an SVG document (`kingpin plot` writes them) and its caption.
#[derive(Debug, Clone)]
pub struct Figure {
    pub caption: String,
    pub svg: String,
}

impl Figure {
    /// The figure of an SVG document; refuses text without an `<svg` element. An XML
    /// declaration and anything before the `<svg` element are dropped (inline SVG in HTML has none).
    pub fn new(caption: &str, svg: &str) -> Result<Figure, String> {
        let start = svg
            .find("<svg")
            .ok_or_else(|| format!("{caption}: no <svg> element"))?;
        let end = svg
            .rfind("</svg>")
            .ok_or_else(|| format!("{caption}: no </svg> end tag"))?;
        Ok(Figure {
            caption: caption.to_string(),
            svg: svg[start..end + "</svg>".len()].to_string(),
        })
    }
}

/// The page with `figures` inline (as `<figure>` elements holding the SVG) after the reference.
pub fn index_html_with_figures(figures: &[Figure]) -> String {
    let mut figs = String::new();
    if !figures.is_empty() {
        figs.push_str("\n<h2>Figures</h2>\n<p>Drawn by <code>kingpin plot</code> for the default parameter set and road C.</p>\n");
        for f in figures {
            figs.push_str(&format!(
                "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
                f.svg,
                esc(&f.caption)
            ));
        }
    }
    let mut rows = String::new();
    for v in variables::table() {
        let start = match (v.ty, v.start) {
            (VarType::Boolean, Some(s)) => (if s != 0.0 { "true" } else { "false" }).into(),
            (_, Some(s)) => crate::description::fmt_num(s),
            (_, None) => "-".into(),
        };
        let unit = match (v.unit, v.display_unit) {
            (Some(u), Some(d)) => format!("{u} (display {d})"),
            (Some(u), None) => u.to_string(),
            _ => "-".into(),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&v.name),
            v.vr,
            c_name(&v.name),
            crate::rust_source::type_name(v.ty),
            v.causality.as_str(),
            esc(&unit),
            esc(&start),
            esc(&v.description)
        ));
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{id} FMU</title>
<style>body{{font-family:sans-serif;max-width:80em;margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #aaa;padding:2px 6px;font-size:90%}}</style>
</head><body>
<h1>{id}: tractor-semitrailer kingpin force (FMI 2.0 Co-Simulation)</h1>
<p>A 9-DOF pitch-plane model of a tractor-semitrailer (tractor body bounce and pitch, semitrailer
body bounce and pitch, six unsprung axle masses) that turns road roughness under the six axles
into <code>F</code>, the dynamic vertical force of the fifth wheel on the semitrailer at the
kingpin. GUID <code>{guid}</code>, crate version {ver}.</p>

<h2>Reference</h2>
<p>The model, its parameters (section 4.1, with the misprint k_14 = k_15 = k_16 = 250 000 N/m
corrected to 2 500 000 N/m as eq. (74) requires) and the spectral method follow the paper
<em>Application of Modelling and Simulation in Durability Tests of Vehicles and Their
Components</em>; equation numbers in the descriptions refer to it.</p>
{figs}
<h2>Conventions</h2>
<ul>
<li>SI units throughout; <code>v</code> is in m/s (display unit km/h).</li>
<li>Displacements are measured from static equilibrium, positive up; the road heights
<code>zeta_k</code> are positive up. Pitch angles follow eqs. (4)-(5), e.g.
alpha_S = (z_2 - z_1)/L_12: positive when the rear (axle 2) side is higher.</li>
<li><code>F</code> is the dynamic part only, positive up on the semitrailer;
<code>F_total = F_stat + F</code>.</li>
<li>Road PSD S_d(Omega) is one-sided over the angular spatial frequency Omega [rad/m];
ISO 8608 class k (A = 1 ... H = 8) has S_d0 = 4^(k-1)·1e-6 m³/rad at Omega_0 = 1 rad/m.</li>
<li><code>sigma_F</code>, <code>F_max = F_stat + 3 sigma_F</code>, <code>F_min = F_stat - 3 sigma_F</code>
are the spectral predictions (eqs. 62-70) for the road parameters at speed <code>v</code> over 0..f_max,
for a single road track (axles 2-6 follow axle 1), whatever road_source is used.</li>
<li>Velocities of the generalized coordinates are named <code>der(z_1)</code>, <code>der(z_11)</code>, ...</li>
</ul>

<h2>Road sources and modes</h2>
<ul>
<li><code>road_source = 1</code>: the six inputs <code>zeta_1 ... zeta_6</code> are the road heights under axles 1-6.</li>
<li><code>road_source = 2</code>: only <code>zeta_1</code> is used; axles 2-6 see it delayed by
theta_k = (distance of axle k behind axle 1)/v, eqs. (26)-(30).</li>
<li><code>road_source = 3</code>: internal seeded ISO 8608 road (<code>road_class</code>, <code>S_d0</code>,
<code>Omega_0</code>, <code>w</code>, <code>L_min</code>, <code>L_max</code>, <code>f_max</code>, <code>df</code>, <code>seed</code>).</li>
<li><code>mode = 1</code>: time-domain integration, exact discretization of the linear model for each
communication step h (any h &gt; 0, variable). With <code>fmi2SetRealInputDerivatives</code> (order 1)
the inputs are held first-order over the step, otherwise zero-order; after the step the inputs take
their held end values and the slopes expire.</li>
<li><code>mode = 2</code>: spectral IDFT playback (the linear model: it refuses the nonlinear options).</li>
<li>Nonlinear model (mode 1): <code>tire_liftoff</code> (Boolean), bump stops
<code>gap_c_i</code>/<code>gap_r_i</code> (start INF = no stop) with <code>k_bs_i</code>, rebound damping
<code>c_reb_i</code> (start c_i; while not set it follows c_i), dry friction <code>F_fr_i</code> with
<code>v_fr</code>. Outputs <code>N_i</code> (total tire forces), <code>B_i</code> (bump-stop forces) and the
Boolean <code>contact_i</code>; with every option off the model is the linear one, bit for bit.</li>
</ul>
<p>Parameters have variability fixed: set them before <code>fmi2ExitInitializationMode</code>. Bad values are
refused with a logged error naming the parameter.</p>

<h2>Value references</h2>
<p>Frozen (a shipped value reference never changes or is reused; the FMU's source keeps them in
the append-only list <code>modelDescription/value_references.txt</code>), grouped: inputs from {i}, outputs of the core from {o} (F = {o}), F_total = {fo},
calculated parameters from {c}, model parameters from {p}, further Real parameters from {fp},
Integer parameters from {ip}, the Boolean parameter tire_liftoff at 3000. C/C++: <code>#include "kingpin_fmu.h"</code> defines
<code>KINGPIN_VR_&lt;name&gt;</code> for each (characters other than letters, digits and _ dropped,
e.g. <code>KINGPIN_VR_der_z_1</code>), <code>KINGPIN_GUID</code> and <code>KINGPIN_MODEL_IDENTIFIER</code>.</p>

<h2>Capabilities</h2>
<p>Co-Simulation only; variable communication step size; input interpolation (first derivatives);
get/set and serialize FMU state; no output derivatives, no directional derivatives. Log categories:
logStatusError, logStatusWarning, logCalls.</p>

<h2>Variables</h2>
<table><tr><th>name</th><th>vr</th><th>C constant</th><th>type</th><th>causality</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        id = MODEL_IDENTIFIER,
        guid = guid(),
        ver = VERSION,
        i = group::INPUT.first,
        o = group::OUTPUT.first,
        fo = group::FMU_OUTPUT.first,
        c = group::CALCULATED.first,
        p = group::PARAM.first,
        fp = group::FMU_PARAM.first,
        ip = group::INTEGER.first,
        rows = rows,
        figs = figs
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const SVG: &str = "<?xml version=\"1.0\"?>\n<svg width=\"10\" height=\"10\" xmlns=\"http://www.w3.org/2000/svg\"><text>a &amp; b</text></svg>\n";

    #[test]
    fn the_page_without_figures_has_no_svg_and_no_figures_section() {
        let page = index_html();
        assert!(!page.contains("<svg") && !page.contains("<h2>Figures</h2>"));
        assert_eq!(page, index_html_with_figures(&[]));
    }

    #[test]
    fn figures_are_inline_in_order_without_their_xml_declaration() {
        let figs = [
            Figure::new("first.svg", SVG).unwrap(),
            Figure::new("second <2>.svg", &SVG.replace("a &amp; b", "c")).unwrap(),
        ];
        let page = index_html_with_figures(&figs);
        assert_eq!(page.matches("<svg ").count(), 2);
        assert!(!page.contains("<?xml"));
        let first = page.find("<text>a &amp; b</text>").unwrap();
        let second = page.find("<text>c</text>").unwrap();
        assert!(page.find("<h2>Figures</h2>").unwrap() < first && first < second);
        assert!(page.contains("<figcaption>second &lt;2&gt;.svg</figcaption>"));
        // The figures come before the variable table.
        assert!(second < page.find("<h2>Variables</h2>").unwrap());
    }

    #[test]
    fn text_without_an_svg_element_is_refused_by_name() {
        let e = Figure::new("plot.png", "\u{89}PNG").unwrap_err();
        assert!(e.contains("plot.png") && e.contains("<svg>"), "{e}");
        let e = Figure::new("cut.svg", "<svg width=\"1\">").unwrap_err();
        assert!(e.contains("cut.svg") && e.contains("</svg>"), "{e}");
    }
}

//! `kingpin road`: the one-sided PSD of a measured profile (Welch), its fit S_d0, w and
//! ISO 8608 class (docs/roads.md); or the profile as read.
use crate::args::{CrgTrackArgs, MeasuredProfileArgs, ModelArgs};
use crate::roads::{analyze_profile, ProfileAnalysis};
use clap::Args;
use kingpin::road::profile::LongitudinalProfile;
use kingpin::road::IsoClass;

/// One-sided PSD of a measured profile (Welch), its fit S_d0, w and ISO 8608 class
#[derive(Debug, Args)]
#[command(
    long_about = None,
    after_help = "Welch: periodic Hann window, 50 % overlap, each segment's least-squares line \
                  removed (as scipy.signal.welch with detrend='linear': a constant grade does not \
                  change the estimate); S_d(Omega) = G(n)/(2 pi) in m^3/rad over Omega = 2 pi n \
                  [rad/m], one-sided. The fit is least squares of log S_d = log S_d0 - w \
                  log(Omega/Omega_0), Omega_0 = 1 rad/m, each bin weighted 1/Omega, over the band \
                  the profile resolves (bin 4 .. 0.8 Nyquist) within [L_min, L_max] of the \
                  vehicle. ISO class k spans S_d0 in [4^(k-1.5), 4^(k-0.5)] 1e-6. CSV header: \
                  S_d0,w,iso_class,length_m,dx_m; with --psd: Omega,S_d,S_d_fit"
)]
pub struct RoadCmdArgs {
    #[command(flatten)]
    pub measured: MeasuredProfileArgs,
    /// Welch segment length in m, rounded to an even number of samples [default: 4096 dx m
    /// (204.8 m at dx = 0.05 m), or the profile's largest power of two of samples times dx]
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub segment: Option<f64>,
    #[command(flatten)]
    pub track: CrgTrackArgs,
    /// Print the estimate and the fitted line per Welch bin as CSV (Omega,S_d,S_d_fit)
    #[arg(long)]
    pub psd: bool,
    /// Print the profile as read (CSV x,z; e.g. to convert a .crg) instead of its PSD
    #[arg(long = "print-profile", conflicts_with_all = ["psd", "csv"])]
    pub print_profile: bool,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Print CSV instead of the text report
    #[arg(long)]
    pub csv: bool,
}

/// `kingpin road`: the PSD estimate, its fit and class.
pub fn road(o: &RoadCmdArgs) -> Result<String, String> {
    let vehicle = o.model.vehicle()?;
    let road = vehicle.params.road;
    let p = o.measured.load(&o.track)?;
    if o.print_profile {
        return Ok(profile_csv(&p));
    }
    let a = analyze_profile(&o.measured.profile, p, o.segment, &road)?;
    let (class, inside) = a.fit.iso_class();
    if !inside {
        eprintln!(
            "kingpin road: note: S_d0 = {:e} m^3/rad lies beyond the ISO 8608 classes A..H; reported as the nearest, {}",
            a.fit.S_d0,
            class.letter()
        );
    }
    Ok(if o.psd {
        psd_csv(&a)
    } else if o.csv {
        fit_csv(&a, class)
    } else {
        report(&a, class)
    })
}

/// `--print-profile`: the profile as read, CSV x,z.
fn profile_csv(p: &LongitudinalProfile) -> String {
    let mut s = String::from("x,z\n");
    for (i, z) in p.z.iter().enumerate() {
        s.push_str(&format!("{:?},{z:?}\n", p.x0 + i as f64 * p.dx));
    }
    s
}

/// `--psd`: the estimate and the fitted line per Welch bin (the bin at Omega = 0 left out).
fn psd_csv(a: &ProfileAnalysis) -> String {
    let mut s = String::from("Omega,S_d,S_d_fit\n");
    for (&om, &sd) in a.est.omega.iter().zip(&a.est.s).skip(1) {
        s.push_str(&format!("{om:?},{sd:?},{:?}\n", a.fit.S_d(om)));
    }
    s
}

/// `--csv`: the fit and the class in one row.
fn fit_csv(a: &ProfileAnalysis, class: IsoClass) -> String {
    let p = &a.profile;
    let mut s = String::from("S_d0,w,iso_class,length_m,dx_m\n");
    s.push_str(&format!(
        "{:?},{:?},{},{:?},{:?}\n",
        a.fit.S_d0,
        a.fit.w,
        class.letter(),
        p.length(),
        p.dx
    ));
    s
}

/// The text report: the profile, the Welch estimate, the band, the fit and the class.
fn report(a: &ProfileAnalysis, class: IsoClass) -> String {
    let p = &a.profile;
    let (lo, hi) = a.fit.band;
    let k = class.index() as i32;
    let mut s = format!(
        "profile  {}: {} samples every {} m, {} m\n",
        a.file,
        p.z.len(),
        p.dx,
        p.length()
    );
    s.push_str(&format!(
        "Welch    Hann, 50 % overlap, {} segments of {} samples ({} m)\n",
        a.est.segments,
        a.est.nperseg,
        a.est.nperseg as f64 * p.dx
    ));
    s.push_str(&format!(
        "band     Omega {lo:.4} .. {hi:.4} rad/m (wavelengths {:.3} .. {:.3} m), {} bins\n",
        2.0 * std::f64::consts::PI / hi,
        2.0 * std::f64::consts::PI / lo,
        a.fit.bins
    ));
    s.push_str(&format!(
        "fit      S_d0 = {:.4e} m^3/rad at Omega_0 = 1 rad/m, w = {:.4}\n",
        a.fit.S_d0, a.fit.w
    ));
    s.push_str(&format!(
        "class    ISO 8608 {} (S_d0 {:.2e} .. {:.2e}, mean {:.2e} m^3/rad)\n",
        class.letter(),
        4f64.powf(k as f64 - 1.5) * 1e-6,
        4f64.powf(k as f64 - 0.5) * 1e-6,
        class.S_d0()
    ));
    s
}

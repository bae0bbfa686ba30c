//! The CSV log of a run, one line per episode: its writer and its reader.

/// One episode's line of the CSV log.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EpisodeLog {
    /// 1-based.
    pub episode: usize,
    /// Scenario.
    pub area_m: f64,
    /// Scenario.
    pub max_bs: usize,
    /// Σ over the steps of `R_vol + R_net + R_topo`.
    pub reward: f64,
    /// Σ R_vol.
    pub r_vol: f64,
    /// Σ R_net.
    pub r_net: f64,
    /// Σ R_topo.
    pub r_topo: f64,
    /// At the last step.
    pub c_term: f64,
    /// At the last step.
    pub c_vert: f64,
    /// At the last step.
    pub c_corr: f64,
    /// At the last step.
    pub c_conn: f64,
    /// Stations whose gate is open at the last step.
    pub deployed: usize,
    /// Learner updates so far.
    pub updates: u64,
    /// Wall time since the start of training (over resumes), s.
    pub wall_s: f64,
    /// The noise-free validation return after this episode, when one was run (every
    /// `validate_every` episodes).
    pub val_reward: Option<f64>,
    /// The validation scenarios' task success rate, when [`Select::PlanSuccess`] validated.
    pub val_success: Option<f64>,
    /// Their mean outage slots per plan, likewise.
    pub val_outage_slots: Option<f64>,
}

/// The CSV header of [`EpisodeLog`].
pub const CSV_HEADER: &str = "episode,area_m,max_bs,reward,r_vol,r_net,r_topo,c_term,c_vert,c_corr,c_conn,deployed,updates,wall_s,val_reward,val_success,val_outage_slots";

impl EpisodeLog {
    /// One CSV line (no newline).
    pub fn csv(&self) -> String {
        format!(
            "{},{},{},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{},{},{:.3},{},{},{}",
            self.episode,
            self.area_m,
            self.max_bs,
            self.reward,
            self.r_vol,
            self.r_net,
            self.r_topo,
            self.c_term,
            self.c_vert,
            self.c_corr,
            self.c_conn,
            self.deployed,
            self.updates,
            self.wall_s,
            self.val_reward
                .map(|v| format!("{v:.6}"))
                .unwrap_or_default(),
            self.val_success
                .map(|v| format!("{v:.6}"))
                .unwrap_or_default(),
            self.val_outage_slots
                .map(|v| format!("{v:.1}"))
                .unwrap_or_default()
        )
    }

    /// Reads a log that [`run`] wrote ([`CSV_HEADER`], then one [`EpisodeLog::csv`] line per
    /// episode), by the header's names. Logs written before the last columns existed read too
    /// (those columns are empty). The error names the line.
    pub fn read_log(text: &str) -> Result<Vec<EpisodeLog>, String> {
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
        let want: Vec<&str> = CSV_HEADER.split(',').collect();
        // Every column the writer writes, in its order; the optional ones may be missing at the end.
        let optional = ["val_success", "val_outage_slots"];
        if header.len() > want.len()
            || header != want[..header.len()]
            || want[header.len()..].iter().any(|c| !optional.contains(c))
        {
            return Err("not an hdnf training log (its header is not the writer's)".into());
        }
        let mut out = Vec::new();
        for (i, line) in lines.enumerate() {
            let f: Vec<&str> = line.split(',').collect();
            let bad = |col: &str| format!("line {}: bad {col}", i + 2);
            let at = |col: &str| {
                f.get(want.iter().position(|c| *c == col).unwrap_or(usize::MAX))
                    .copied()
                    .unwrap_or("")
            };
            let num = |col: &str| at(col).parse::<f64>().map_err(|_| bad(col));
            let int = |col: &str| at(col).parse::<u64>().map_err(|_| bad(col));
            let opt = |col: &str| match at(col) {
                "" => Ok(None),
                v => v.parse::<f64>().map(Some).map_err(|_| bad(col)),
            };
            out.push(EpisodeLog {
                episode: int("episode")? as usize,
                area_m: num("area_m")?,
                max_bs: int("max_bs")? as usize,
                reward: num("reward")?,
                r_vol: num("r_vol")?,
                r_net: num("r_net")?,
                r_topo: num("r_topo")?,
                c_term: num("c_term")?,
                c_vert: num("c_vert")?,
                c_corr: num("c_corr")?,
                c_conn: num("c_conn")?,
                deployed: int("deployed")? as usize,
                updates: int("updates")?,
                wall_s: num("wall_s")?,
                val_reward: opt("val_reward")?,
                val_success: opt("val_success")?,
                val_outage_slots: opt("val_outage_slots")?,
            });
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(episode: usize, val: Option<f64>) -> EpisodeLog {
        EpisodeLog {
            episode,
            area_m: 3500.0,
            max_bs: 20,
            reward: -12.5,
            r_vol: 1.25,
            r_net: 0.5,
            r_topo: -14.25,
            c_term: 0.75,
            c_vert: 0.5,
            c_corr: 1.0,
            c_conn: 0.125,
            deployed: 17,
            updates: 1234,
            wall_s: 98.5,
            val_reward: val,
            val_success: val.map(|v| v / 100.0),
            val_outage_slots: val.map(|_| 12.5),
        }
    }

    /// What the writer writes, the reader reads, old logs without the last columns too, and a
    /// bad field is named with its line.
    #[test]
    fn the_log_reads_back() {
        let logs = [line(1, None), line(2, Some(42.5))];
        let text = std::iter::once(CSV_HEADER.to_string())
            .chain(logs.iter().map(EpisodeLog::csv))
            .collect::<Vec<_>>()
            .join("\n");
        assert_eq!(EpisodeLog::read_log(&text).unwrap(), logs);
        let old_header = CSV_HEADER
            .strip_suffix(",val_success,val_outage_slots")
            .unwrap();
        let old = format!(
            "{old_header}\n{}",
            logs[0].csv().rsplitn(3, ',').last().unwrap()
        );
        assert_eq!(EpisodeLog::read_log(&old).unwrap(), vec![line(1, None)]);
        let bad = text.replacen("-12.500000", "x", 1);
        assert_eq!(
            EpisodeLog::read_log(&bad).unwrap_err(),
            "line 2: bad reward"
        );
        assert!(EpisodeLog::read_log("episode,reward\n1,2").is_err());
    }
}

//! `hdnf serve`: the runtime, the store, the workers, the listener and the graceful shutdown.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

use anyhow::Context;
use hdnf_http::jobs::{Config, Jobs};
use hdnf_http::store::Store;
use hdnf_http::{AppState, app_with};

use crate::cli::CliError;

/// How the log lines are written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LogFormat {
    /// For a terminal.
    Text,
    /// One JSON object per line (a log collector's input).
    Json,
}

/// Where the jobs are kept.
pub enum StoreAt {
    /// The embedded redb store in this directory (one process).
    Dir(PathBuf),
    /// A PostgreSQL database (any number of replicas).
    Postgres(String),
}

impl StoreAt {
    fn open(&self, cfg: Config) -> Result<Jobs, CliError> {
        match self {
            StoreAt::Dir(data) => {
                let store =
                    Store::open(data).map_err(|e| CliError::Input(format!("--data: {e}")))?;
                Jobs::start(store, cfg).map_err(|e| CliError::Other(anyhow::anyhow!("{e}")))
            }
            #[cfg(feature = "postgres")]
            StoreAt::Postgres(url) => Jobs::start_postgres(url, None, cfg)
                .map_err(|e| CliError::Input(format!("--store: {e}"))),
            #[cfg(not(feature = "postgres"))]
            StoreAt::Postgres(_) => Err(CliError::Input(
                "--store: this build has no PostgreSQL store; build with `--features postgres` \
                 (docs/DEPLOY.md)"
                    .into(),
            )),
        }
    }

    fn describe(&self) -> String {
        match self {
            StoreAt::Dir(d) => format!("redb in {}", d.display()),
            // The URL without its password.
            StoreAt::Postgres(url) => match url.split_once('@') {
                Some((_, host)) => format!("postgres://…@{host}"),
                None => url.clone(),
            },
        }
    }
}

pub fn serve(
    addr: SocketAddr,
    store: &StoreAt,
    static_dir: PathBuf,
    cfg: Config,
    grace: Duration,
    log_format: LogFormat,
    access: hdnf_http::Access,
) -> Result<(), CliError> {
    let filter = || {
        tracing_subscriber::EnvFilter::try_from_default_env()
            .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info,tower_http=info"))
    };
    match log_format {
        LogFormat::Text => tracing_subscriber::fmt()
            .with_env_filter(filter())
            .with_writer(std::io::stderr)
            .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
            .init(),
        LogFormat::Json => tracing_subscriber::fmt()
            .json()
            .with_current_span(true)
            .with_env_filter(filter())
            .with_writer(std::io::stderr)
            .init(),
    }
    if !addr.ip().is_loopback() && access.auth_token.is_none() {
        tracing::warn!(
            %addr,
            "listening beyond loopback with no authentication: whoever reaches this address can \
             submit, read, cancel and delete jobs; give --auth-token-file, or put an \
             authenticating reverse proxy in front"
        );
    }
    if access.auth_token.is_some() {
        tracing::info!("the API asks for the bearer token of --auth-token-file");
    }
    // The learned policies: loaded and made runnable once, before the first request.
    match hdnf_policy::registry::policies() {
        Ok(p) => tracing::info!(
            policies = p.len(),
            "learned deployers loaded: {}",
            p.iter().map(|p| p.name()).collect::<Vec<_>>().join(", ")
        ),
        Err(e) => tracing::warn!("no learned deployers: {e}"),
    }
    let jobs = store.open(cfg.clone())?;
    let (queued, _) = jobs.counts();
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("starting the async runtime")?;
    rt.block_on(async move {
        let listener = tokio::net::TcpListener::bind(addr).await.map_err(|e| CliError::Input(format!("--addr: cannot listen on {addr}: {e}")))?;
        let (tx, rx) = tokio::sync::watch::channel(false);
        let state = AppState { jobs: jobs.clone(), static_dir: static_dir.clone(), shutdown: rx };
        tracing::info!(%addr, store = %store.describe(), static_dir = %static_dir.display(), workers = cfg.workers, max_queue = cfg.max_queue, requeued = queued, "hdnf serve: listening on http://{addr}/");
        let draining = jobs.clone();
        let shutdown = async move {
            wait_for_signal().await;
            // Not ready from the first moment: a load balancer stops sending before the
            // listener closes.
            draining.begin_drain();
            tracing::info!("shutting down: refusing new jobs, ending open streams");
            let _ = tx.send(true);
        };
        axum::serve(listener, app_with(state, &access)).with_graceful_shutdown(shutdown).await.context("serving")?;
        let j = jobs.clone();
        tokio::task::spawn_blocking(move || j.shutdown(grace)).await.context("stopping the workers")?;
        tracing::info!("stopped; unfinished jobs stay queued in the store");
        Ok::<(), CliError>(())
    })
}

async fn wait_for_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! { _ = ctrl_c => {}, _ = term => {} }
}

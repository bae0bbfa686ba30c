//! The job event streams: Server-Sent Events of one job, and a plan submitted and streamed as
//! NDJSON; both replay the past events, then follow the live ones.

use super::*;

fn is_terminal(e: &JobEvent) -> bool {
    crate::jobs::is_terminal(&e.event)
}

/// Forwards a job's events (the past ones after `after`, then the live ones) into a channel
/// until the job is over, the client goes away, or the service shuts down.
fn forward(
    st: &AppState,
    id: String,
    after: Option<usize>,
    past: Vec<Arc<JobEvent>>,
    rx: Option<broadcast::Receiver<Arc<JobEvent>>>,
) -> mpsc::Receiver<Arc<JobEvent>> {
    let (tx, out) = mpsc::channel::<Arc<JobEvent>>(256);
    let jobs = st.jobs.clone();
    let mut shutdown = st.shutdown.clone();
    tokio::spawn(async move {
        let mut last = after;
        for e in past {
            if after.is_some_and(|a| e.seq <= a) {
                continue;
            }
            last = Some(e.seq);
            let end = is_terminal(&e);
            if tx.send(e).await.is_err() || end {
                return;
            }
        }
        let Some(mut rx) = rx else { return };
        loop {
            tokio::select! {
                r = rx.recv() => match r {
                    Ok(e) => {
                        if last.is_some_and(|l| e.seq <= l) { continue; }
                        last = Some(e.seq);
                        let end = is_terminal(&e);
                        if tx.send(e).await.is_err() || end { return; }
                    }
                    Err(broadcast::error::RecvError::Lagged(_)) => {
                        let (jobs, id2) = (jobs.clone(), id.clone());
                        let missed = tokio::task::spawn_blocking(move || jobs.events_after(&id2, last))
                            .await
                            .unwrap_or_default();
                        for e in missed {
                            last = Some(e.seq);
                            let end = is_terminal(&e);
                            if tx.send(e).await.is_err() || end { return; }
                        }
                    }
                    Err(broadcast::error::RecvError::Closed) => return,
                },
                _ = shutdown.changed() => return,
            }
        }
    });
    out
}

/// A job's progress as Server-Sent Events: `accepted`, each stage with its partial result
/// (`stage_one`, `deploy_snapshot`…, `deployed`, `pruned`, `trajectory`…, `metrics`), then
/// `done`, `failed` or `cancelled`. Past events are replayed first; a client that reconnects
/// with `Last-Event-ID` (its last event's `seq`, which is the SSE `id`) gets only the later ones,
/// from any replica.
#[utoipa::path(get, path = "/api/v1/jobs/{id}/events", tag = "jobs", params(("id" = String, Path, description = "Job id"),
        ("Last-Event-ID" = Option<String>, Header, description = "The `seq` of the last event received: only later events are sent")),
    responses(
        (status = 200, description = "An SSE stream: each event is named after its JobEvent's `event`, has its `seq` as `id`, and the JobEvent as JSON in `data`", content_type = "text/event-stream", body = crate::model::SseEvent),
        (status = 404, body = Problem, content_type = "application/problem+json"),
    ))]
pub(crate) async fn events(
    State(st): State<AppState>,
    Path(id): Path<String>,
    headers: axum::http::HeaderMap,
) -> Result<Sse<impl Stream<Item = Result<Event, Infallible>>>, ApiError> {
    let after = headers
        .get("last-event-id")
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.trim().parse::<usize>().ok());
    let jobs = st.jobs.clone();
    let id2 = id.clone();
    let sub = tokio::task::spawn_blocking(move || jobs.subscribe(&id2))
        .await
        .map_err(blocking_err)??;
    let rx = forward(&st, id, after, sub.past, sub.rx);
    let stream = futures_util::StreamExt::map(ReceiverStream::new(rx), |e| {
        let data = serde_json::to_string(&*e).unwrap_or_default();
        Ok(Event::default()
            .event(e.event.clone())
            .id(e.seq.to_string())
            .data(data))
    });
    Ok(Sse::new(stream).keep_alive(KeepAlive::new().interval(Duration::from_secs(10))))
}

/// Submit a plan and stream its events as NDJSON (one JobEvent per line) until it is over: the
/// same events as the SSE route, for curl and scripts.
#[utoipa::path(post, path = "/api/v1/plan/stream", tag = "jobs", request_body = PlanRequest,
    responses(
        (status = 200, description = "NDJSON: one JobEvent per line", content_type = "application/x-ndjson", body = JobEvent),
        (status = 400, body = Problem, content_type = "application/problem+json"),
        (status = 413, body = Problem, content_type = "application/problem+json"),
        (status = 415, body = Problem, content_type = "application/problem+json"),
        (status = 422, body = Problem, content_type = "application/problem+json"),
        (status = 429, body = Problem, content_type = "application/problem+json"),
        (status = 503, body = Problem, content_type = "application/problem+json"),
    ))]
pub(crate) async fn plan_stream(
    State(st): State<AppState>,
    ApiJson(req): ApiJson<PlanRequest>,
) -> Result<Response, ApiError> {
    let jobs = st.jobs.clone();
    let (view, sub) = tokio::task::spawn_blocking(move || -> Result<_, ApiError> {
        let v = jobs.submit(req)?;
        let sub = jobs.subscribe(&v.id)?;
        Ok((v, sub))
    })
    .await
    .map_err(blocking_err)??;
    let rx = forward(&st, view.id.clone(), None, sub.past, sub.rx);
    let lines = futures_util::StreamExt::map(ReceiverStream::new(rx), |e| {
        let mut line = serde_json::to_vec(&*e).unwrap_or_default();
        line.push(b'\n');
        Ok::<_, Infallible>(axum::body::Bytes::from(line))
    });
    let mut resp = Response::new(Body::from_stream(lines));
    resp.headers_mut().insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("application/x-ndjson"),
    );
    if let Ok(v) = HeaderValue::from_str(&view.links.self_) {
        resp.headers_mut().insert(header::LOCATION, v);
    }
    Ok(resp)
}
